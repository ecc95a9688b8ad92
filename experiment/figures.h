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

// One of the paper's Figures 7-9 as data: the file it goes to and its bars.
struct ResultFigure {
  std::string file;  // fig7.png, fig8.png, fig9.png for Forest8, 10 and 12; scenarios.png for scenario files
  std::vector<render::ResultRow> rows;
};

// Draws a figure into a kFigureWidth x kFigureHeight PNG. Only a program makes OpenGL contexts, so
// the program that runs an experiment supplies this; the experiment library draws nothing itself.
using FigurePainter = std::function<void(const std::filesystem::path& png, const ResultFigure& figure)>;

// The paper's Figures 7-9 from the table: per preset in the table, grouped bars of CR, SR and EC per
// planner (and preset, where a planner runs several) for each configuration, with the standard
// deviation over seeds; the scenario files' rows share one figure. In the table's order.
std::vector<ResultFigure> result_figures(const Table4& table);

}  // namespace farlab::experiment
