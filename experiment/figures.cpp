#include "experiment/figures.h"

#include <fmt/format.h>

#include <algorithm>

namespace farlab::experiment {

namespace {

// The x-axis label of a configuration, as `plot --results` writes it.
std::string configuration_label(const Table4Row& r) {
  if (!r.configuration) return r.scenario_file;
  return fmt::format("{} PoIs\n{} fires, {} obst.", r.configuration->pois, r.configuration->fires,
                     r.configuration->obstacles);
}

std::string figure_file(const std::string& preset) {
  if (preset == "forest8") return "fig7.png";
  if (preset == "forest10") return "fig8.png";
  if (preset == "forest12") return "fig9.png";
  return "scenarios.png";
}

}  // namespace

std::vector<ResultFigure> result_figures(const Table4& table) {
  std::vector<ResultFigure> figures;
  for (const Table4Row& r : table.rows) {
    const std::string file = figure_file(r.preset);
    auto figure = std::find_if(figures.begin(), figures.end(), [&](const ResultFigure& f) { return f.file == file; });
    if (figure == figures.end()) figure = figures.insert(figures.end(), ResultFigure{file, {}});
    render::ResultRow row;
    row.group = r.preset.empty() ? "scenarios" : r.preset;
    row.configuration = configuration_label(r);
    row.planner = several_presets(table, r.planner) ? fmt::format("{} ({})", r.planner, r.preset_label()) : r.planner;
    row.coverage = r.coverage;
    row.safety = r.safety;
    row.energy = r.energy;
    row.runs = r.seeds;
    figure->rows.push_back(std::move(row));
  }
  return figures;
}

}  // namespace farlab::experiment
