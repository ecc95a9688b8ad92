#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiment/figures.h"
#include "experiment/table4.h"
#include "planners/registry.h"

namespace farlab::experiment {

// What a report wrote.
struct ReportOutcome {
  Table4 table;
  std::vector<std::filesystem::path> files;  // table4.md, table4.csv, the figures
  std::vector<std::string> warnings;         // a damaged last line, a repeated job
};

// Reads FOLDER/results.jsonl, without changing it (an experiment may be appending to it), and
// writes FOLDER/table4.md, table4.csv, dynamic.md (on spreading fire), front.md (with exact fronts), fleet.md and
// fleet.csv (with fleets) and, through `paint` (none: no figures), the figures (fig7.png, fig8.png, fig9.png for the
// presets present; scenarios.png for scenario files; fire_*.png and fleet_*.png), each atomically.
// Throws std::invalid_argument when there is no results.jsonl or no finished job in it, FileError for a bad line.
ReportOutcome write_report(const std::filesystem::path& folder, const PlannerRegistry& registry,
                           const FigurePainter& paint);

}  // namespace farlab::experiment
