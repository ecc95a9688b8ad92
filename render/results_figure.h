#pragma once

#include <imgui.h>

#include <cstdint>
#include <optional>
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
  std::size_t chart;  // index into ResultsCharts::charts
  std::size_t panel;  // index into ResultsLayout::panels
};

// How far a chart's y axis goes: a ratio no further than 1, a count as far as its bars do
// (below 0 too, for a negative value).
enum class ChartScale { Ratio, Count };

// What one chart of a group shows: a value of each row drawn (none: no bar).
struct ResultsChart {
  std::string title;
  std::vector<std::optional<MeanStd>> values;  // one per row
  ChartScale scale = ChartScale::Ratio;
  std::string y_label;
};

// A results figure's charts, repeated for every group of rows, `columns` to a line.
struct ResultsCharts {
  std::string title;  // empty: "Results of <group>", or "Results" for several groups
  std::vector<ResultsChart> charts;
  int columns = 3;
};

// A group as a title names it: "Forest8".
std::string display_group(const std::string& group);

// The paper's charts of the rows: CR, SR and EC, one line of three.
ResultsCharts paper_charts(std::span<const ResultRow> rows);

// One chart of the figure: a chart of one group.
struct ResultsPanel {
  std::string group;
  std::size_t chart = 0;
  ImVec2 min;  // top-left corner of the panel, title included
  ChartText text;
  PlotArea area;
};

// Per group (preset) a grid of grouped bar charts (the paper's Figures 7-9: a line of CR, SR and
// EC), with configurations along the x axis, one bar per planner with its standard deviation,
// y from 0 to a round value above the highest bar (error bars included, up to 1 for a ratio),
// and one legend of planners.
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

ResultsLayout layout_results_figure(ImVec2 min, ImVec2 max, std::span<const ResultRow> rows,
                                    const ResultsCharts& charts, const Fonts& fonts);
void draw_results_figure(ImDrawList* dl, ImVec2 min, ImVec2 max, std::span<const ResultRow> rows,
                         const ResultsCharts& charts, const Fonts& fonts, bool background = true);

}  // namespace farlab::render
