#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiment/table4.h"

namespace farlab::experiment {

// The size of each figure, in pixels: one preset's row of three charts.
inline constexpr int kFigureWidth = 1800;
inline constexpr int kFigureHeight = 740;

// The file a group's figure goes to: fig7.png, fig8.png, fig9.png for Forest8, 10 and 12 (the
// paper's Figures 7-9), scenarios.png for the rows of scenario files.
std::string figure_file(const std::string& preset);

// Draws the paper's Figures 7-9 from the table into `folder`: per preset in the table, grouped bars
// of CR, SR and EC per planner (and preset, where a planner runs several) for each configuration,
// with the standard deviation over seeds; the scenario files' rows share one figure. Returns the
// files written; throws std::runtime_error when no offscreen OpenGL context can be made.
std::vector<std::filesystem::path> write_figures(const std::filesystem::path& folder, const Table4& table,
                                                 std::vector<std::string>& warnings);

}  // namespace farlab::experiment
