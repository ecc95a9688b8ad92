#include "experiment/figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <utility>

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

ResultFigure& figure_named(std::vector<ResultFigure>& figures, const std::string& file) {
  auto figure = std::find_if(figures.begin(), figures.end(), [&](const ResultFigure& f) { return f.file == file; });
  if (figure == figures.end()) figure = figures.insert(figures.end(), ResultFigure{file, {}, {}});
  return *figure;
}

render::ResultRow result_row(const Table4& table, const Table4Row& r) {
  render::ResultRow row;
  row.group = r.preset.empty() ? "scenarios" : r.preset;
  row.configuration = configuration_label(r);
  // The ceiling's label names its preset already; the oracle's grey stays its own.
  row.planner = r.dynamic && r.dynamic->ceiling     ? planner_label(r)
                : several_presets(table, r.planner) ? fmt::format("{} ({})", r.planner, r.preset_label())
                                                    : r.planner;
  row.coverage = r.coverage;
  row.safety = r.safety;
  row.energy = r.energy;
  row.runs = r.seeds;
  return row;
}

// The charts on spreading fire, a value per row of `rows`: rescued by class, lost by class, then
// the gap to the clairvoyant ceiling and the robustness pair.
render::ResultsCharts dynamic_charts(const std::vector<const Table4Row*>& rows, const std::string& preset) {
  using render::ChartScale;
  render::ResultsCharts out;
  out.title = fmt::format("Spreading fire on {}: PoIs per flight, by their class at the start", preset);
  const auto chart = [&](std::string title, ChartScale scale, std::string y_label, auto value) {
    render::ResultsChart& c = out.charts.emplace_back();
    c.title = std::move(title);
    c.scale = scale;
    c.y_label = std::move(y_label);
    for (const Table4Row* r : rows) c.values.push_back(value(*r->dynamic, *r));
  };
  // A named struct, not a structured binding: clang before 16 cannot capture a binding in a lambda.
  struct ByStart {
    const char* what;
    std::array<MeanStd, kRiskCount> DynamicColumns::*field;
  };
  for (const ByStart& by :
       {ByStart{"rescued", &DynamicColumns::rescued_by_start}, ByStart{"lost", &DynamicColumns::lost_by_start}})
    for (Risk k : kAllRisks)
      chart(fmt::format("{} PoIs {}", risk_name(k), by.what), ChartScale::Count, "PoIs",
            [&](const DynamicColumns& c, const Table4Row&) -> std::optional<MeanStd> {
              return (c.*by.field)[static_cast<std::size_t>(k)];
            });
  chart("Rescued: gap to the clairvoyant ceiling", ChartScale::Count, "PoIs",
        [](const DynamicColumns& c, const Table4Row&) { return c.oracle_gap; });
  if (std::none_of(rows.begin(), rows.end(), [](const Table4Row* r) { return r->dynamic->unseen.has_value(); }))
    return out;
  chart("CR on its own fire", ChartScale::Ratio, "",
        [](const DynamicColumns& c, const Table4Row& r) -> std::optional<MeanStd> {
          if (!c.unseen) return std::nullopt;
          return r.coverage;
        });
  chart("CR on unseen fires", ChartScale::Ratio, "",
        [](const DynamicColumns& c, const Table4Row&) -> std::optional<MeanStd> {
          if (!c.unseen) return std::nullopt;
          return c.unseen->coverage;
        });
  return out;
}

// The fleets' rows of one figure: per field and configuration (a heading each), the fleet sizes
// along the x axis, a bar per planner (and preset, where a planner runs several), PoIs rescued and lost.
ResultFigure fleet_figure(const std::string& file, const std::vector<const Table4Row*>& rows) {
  ResultFigure figure{file, {}, {}};
  std::set<std::pair<std::string, std::string>> presets;
  for (const Table4Row* r : rows) presets.insert({r->planner, r->preset_label(false)});
  const auto several = [&](const std::string& planner) {
    return std::count_if(presets.begin(), presets.end(), [&](const auto& p) { return p.first == planner; }) > 1;
  };
  for (const Table4Row* r : rows) {
    render::ResultRow row;
    row.group = r->configuration ? fmt::format("{} {}-{}-{}", r->preset, r->configuration->pois,
                                               r->configuration->fires, r->configuration->obstacles)
                                 : r->scenario_file;
    row.configuration = fmt::format("{} UAV{}", r->fleet, r->fleet == 1 ? "" : "s");
    row.planner =
        several(r->planner) ? fmt::format("{} ({})", planner_label(*r), r->preset_label(false)) : planner_label(*r);
    row.coverage = r->coverage;
    row.safety = r->safety;
    row.energy = r->energy;
    row.runs = r->seeds;
    figure.rows.push_back(std::move(row));
  }
  render::ResultsCharts& charts = figure.charts;
  charts.title = fmt::format("Fleets on {}: PoIs per flight against the fleet's size",
                             render::display_group(rows.front()->group()));
  charts.columns = 2;
  for (const auto& [title, value] :
       {std::pair{"PoIs rescued", &FleetColumns::rescued}, std::pair{"PoIs lost", &FleetColumns::lost}}) {
    render::ResultsChart& c = charts.charts.emplace_back();
    c.title = title;
    c.scale = render::ChartScale::Count;
    c.y_label = "PoIs";
    for (const Table4Row* r : rows) c.values.push_back((*r->fleet_columns).*value);
  }
  return figure;
}

}  // namespace

std::vector<ResultFigure> result_figures(const Table4& table) {
  std::vector<ResultFigure> figures;
  for (const Table4Row& r : table.rows)
    figure_named(figures, figure_file(r.preset)).rows.push_back(result_row(table, r));
  for (ResultFigure& f : figures) f.charts = render::paper_charts(f.rows);
  // The rows on spreading fire by figure, in the table's order.
  std::vector<std::pair<std::string, std::vector<const Table4Row*>>> dynamic;
  for (const Table4Row& r : table.rows) {
    if (!r.dynamic) continue;
    const std::string file = "fire_" + (r.preset.empty() ? std::string("scenarios") : r.preset) + ".png";
    auto at = std::find_if(dynamic.begin(), dynamic.end(), [&](const auto& d) { return d.first == file; });
    if (at == dynamic.end()) at = dynamic.insert(dynamic.end(), {file, {}});
    at->second.push_back(&r);
  }
  for (const auto& [file, rows] : dynamic) {
    ResultFigure& figure = figure_named(figures, file);
    for (const Table4Row* r : rows) figure.rows.push_back(result_row(table, *r));
    figure.charts = dynamic_charts(rows, render::display_group(figure.rows.front().group));
    figure.height = kDynamicFigureHeight;
  }
  // The fleets' rows by figure, in the table's order: per field, the sizes in order.
  std::vector<std::pair<std::string, std::vector<const Table4Row*>>> fleets;
  for (const Table4Row& r : table.rows) {
    if (!r.fleet_columns) continue;
    const std::string file = "fleet_" + (r.preset.empty() ? std::string("scenarios") : r.preset) + ".png";
    auto at = std::find_if(fleets.begin(), fleets.end(), [&](const auto& f) { return f.first == file; });
    if (at == fleets.end()) at = fleets.insert(fleets.end(), {file, {}});
    at->second.push_back(&r);
  }
  for (const auto& [file, rows] : fleets) figures.push_back(fleet_figure(file, rows));
  return figures;
}

}  // namespace farlab::experiment
