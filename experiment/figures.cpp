#include "experiment/figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <memory>

#include "render/offscreen_renderer.h"
#include "render/png_file.h"
#include "render/results_figure.h"

namespace farlab::experiment {

namespace {

// The x-axis label of a configuration, as `plot --results` writes it.
std::string configuration_label(const Table4Row& r) {
  if (!r.configuration) return r.scenario_file;
  return fmt::format("{} PoIs\n{} fires, {} obst.", r.configuration->pois, r.configuration->fires,
                     r.configuration->obstacles);
}

}  // namespace

std::string figure_file(const std::string& preset) {
  if (preset == "forest8") return "fig7.png";
  if (preset == "forest10") return "fig8.png";
  if (preset == "forest12") return "fig9.png";
  return "scenarios.png";
}

std::vector<std::filesystem::path> write_figures(const std::filesystem::path& folder, const Table4& table,
                                                 std::vector<std::string>& warnings) {
  // Rows by figure, in the table's order (which the bars and the legend follow).
  std::vector<std::string> files;
  std::map<std::string, std::vector<render::ResultRow>> rows;
  for (const Table4Row& r : table.rows) {
    const std::string file = figure_file(r.preset);
    if (std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
    render::ResultRow row;
    row.group = r.preset.empty() ? "scenarios" : r.preset;
    row.configuration = configuration_label(r);
    row.planner = several_presets(table, r.planner) ? fmt::format("{} ({})", r.planner, r.planner_preset) : r.planner;
    row.coverage = r.coverage;
    row.safety = r.safety;
    row.energy = r.energy;
    row.runs = r.seeds;
    rows[file].push_back(std::move(row));
  }
  std::vector<std::filesystem::path> written;
  if (files.empty()) return written;
  // One renderer (one OpenGL context and font atlas) draws every figure.
  render::OffscreenRenderer renderer(kFigureWidth, kFigureHeight);
  if (!renderer.font_warning().empty()) warnings.push_back(renderer.font_warning());
  for (const std::string& file : files) {
    const std::vector<render::ResultRow>& figure = rows[file];
    const render::Image& image = renderer.render([&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
      render::draw_results_figure(dl, ImVec2(0, 0), size, figure, fonts, false);
    });
    render::write_png_file(folder / file, image);
    written.push_back(folder / file);
  }
  return written;
}

}  // namespace farlab::experiment
