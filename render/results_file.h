#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/mean_std.h"

namespace farlab::render {

// One bar of each metric in Figures 7-9: a planner on a configuration.
struct ResultRow {
  std::string group;          // the figure it belongs to: the preset ("forest8"), or "results"
  std::string configuration;  // the x-axis label; lines split by '\n'
  std::string planner;
  MeanStd coverage, safety, energy;  // CR, SR, EC
  int runs = 0;
};

struct ResultsSummary {
  std::vector<ResultRow> rows;  // by group, then configuration (most PoIs first), then planner
  std::vector<std::string> warnings;
};

// Summarises experiment results given as JSON lines, one object per finished job with
// `planner`, `coverage`, `safety` and `energy`, and its configuration, read tolerantly: from a
// `configuration` object or string, or from top-level `pois`, `fires`, `obstacles` with the
// preset in `field`, `environment`, `scenario_preset`, or `preset` when that names a scenario
// preset (else `preset` is the planner's, as is `planner_preset`), or a `scenario_file` (group
// "scenarios") or `scenario` name. A
// planner run with several presets is shown as "planner (preset)". Blank lines are skipped; an
// unreadable last line (a run cut short while writing) is skipped with a warning. Throws
// FileError naming `source`, the line and the field.
ResultsSummary summarise_results(std::string_view text, std::string_view source);
// Reads a results.jsonl file; throws FileError.
ResultsSummary read_results_file(const std::filesystem::path& path);

}  // namespace farlab::render
