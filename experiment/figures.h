#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "experiment/table4.h"
#include "render/results_figure.h"

namespace farlab::experiment {

// The size of each figure, in pixels: one preset's row of three charts.
inline constexpr int kFigureWidth = 1800;
inline constexpr int kFigureHeight = 740;

// The height of a figure on spreading fire: three lines of charts.
inline constexpr int kDynamicFigureHeight = 1560;

// A figure as data: the file it goes to, its bars and its charts.
struct ResultFigure {
  // fig7.png, fig8.png, fig9.png for Forest8, 10 and 12; scenarios.png for scenario files;
  // fire_forest8.png (fire_scenarios.png) for the rows on spreading fire; fleet_forest8.png
  // (fleet_scenarios.png) for the fleets' rows.
  std::string file;
  std::vector<render::ResultRow> rows;
  render::ResultsCharts charts;
  int width = kFigureWidth, height = kFigureHeight;
};

// Draws a figure into a width x height PNG, its text sized as in a kFigureWidth x kFigureHeight one. Only a program
// makes OpenGL contexts, so the program that runs an experiment supplies this; the experiment library draws nothing
// itself.
using FigurePainter = std::function<void(const std::filesystem::path& png, const ResultFigure& figure)>;

// The paper's Figures 7-9 from the table: per preset in the table, grouped bars of CR, SR and EC per
// planner (and preset, where a planner runs several) for each configuration, with the standard
// deviation over seeds; the scenario files' rows share one figure. In the table's order. Then, per
// preset with rows on spreading fire, their figure: PoIs rescued and lost per planner by the
// class they had at the start, the gap to the clairvoyant ceiling and, where the policies flew
// unseen fires, CR on their own fire beside CR on those. Then, per preset with fleets' rows, their
// figure: PoIs rescued and lost against the fleet's size, a bar per planner (and preset).
std::vector<ResultFigure> result_figures(const Table4& table);

}  // namespace farlab::experiment
