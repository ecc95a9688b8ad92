#pragma once

#include <imgui.h>

#include <array>
#include <string>
#include <vector>

#include "render/chart_axes.h"
#include "render/curves_file.h"
#include "render/fonts.h"

namespace farlab::render {

// One panel of the training figure: a column plotted against the episode.
struct CurvePanel {
  std::string column;  // in the CurveTable
  ChartText text;
  ImVec2 min;     // top-left corner of the panel, title and axis labels included
  PlotArea area;  // where the curves are plotted
};

// The paper's Figures 2-5 as one 2x2 figure: flight steps, collisions, PoI reward (the
// reward_poi column where there is one, else reward) and PoIs visited per episode, each raw
// (faint; a 10-90% band when there are more episodes than pixels) and as a centred
// moving mean (bold).
struct CurvesLayout {
  float title_y = 0;
  ImVec2 legend_min;
  ImVec2 legend_size;
  std::array<CurvePanel, 4> panels;
  int window = 1;       // episodes in the moving mean
  bool banded = false;  // raw values drawn as a 10-90% band per pixel column, not a line
};

// The moving mean's window for that many episodes: about 1% of them, a round number.
int smoothing_window(std::size_t episodes);
// The centred moving mean of `values` over `window` entries, skipping NaN; shorter at the ends.
std::vector<double> moving_mean(const std::vector<double>& values, int window);

CurvesLayout layout_curves_figure(ImVec2 min, ImVec2 max, const CurveTable& table, const std::string& title,
                                  const Fonts& fonts);
void draw_curves_figure(ImDrawList* dl, ImVec2 min, ImVec2 max, const CurveTable& table, const std::string& title,
                        const Fonts& fonts, bool background = true);

}  // namespace farlab::render
