#pragma once

#include <imgui.h>

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "render/chart_axes.h"
#include "render/fonts.h"
#include "render/results_file.h"

namespace farlab::render {

// One bar as drawn: its rectangle and what it stands for.
struct BarPlacement {
  ImVec2 min, max;
  std::size_t row;    // index into the rows drawn
  int metric;         // 0 CR, 1 SR, 2 EC
  std::size_t panel;  // index into ResultsLayout::panels
};

// One chart of the figure: a metric of one group.
struct ResultsPanel {
  std::string group;
  int metric = 0;
  ImVec2 min;  // top-left corner of the panel, title included
  ChartText text;
  PlotArea area;
};

// The paper's Figures 7-9: per group (preset) a row of three grouped bar charts, CR, SR and
// EC, with configurations along the x axis, one bar per planner with its standard deviation,
// y from 0 to a round value above the highest bar (error bars included, up to 1 as all three
// are ratios), and one legend of planners.
struct ResultsLayout {
  float title_y = 0;
  std::string title;
  ImVec2 legend_min;
  ImVec2 legend_size;
  std::vector<std::string> planners;                     // legend order
  std::vector<std::uint32_t> colors;                     // of each planner's bars
  std::vector<std::pair<std::string, ImVec2>> headings;  // a row's preset and where it is written
  std::vector<ResultsPanel> panels;
  std::vector<BarPlacement> bars;
};

// The colour of a planner's bars by its name, the same in every figure; `index` picks one for
// planners without a colour of their own.
std::uint32_t planner_color(const std::string& planner, std::size_t index);

ResultsLayout layout_results_figure(ImVec2 min, ImVec2 max, std::span<const ResultRow> rows, const Fonts& fonts);
void draw_results_figure(ImDrawList* dl, ImVec2 min, ImVec2 max, std::span<const ResultRow> rows, const Fonts& fonts,
                         bool background = true);

}  // namespace farlab::render
