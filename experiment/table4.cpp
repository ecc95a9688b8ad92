#include "experiment/table4.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

namespace farlab::experiment {

namespace {

// Where a record's row sorts; the position of a planner and preset in the registry, names after.
struct RowKey {
  int group_rank;  // preset side; scenario files after every preset
  std::string group;
  int pois, fires, obstacles;  // negated: the hardest configuration first
  int planner_rank;
  std::string planner;
  int preset_rank;
  std::string planner_preset;
  auto tie() const {
    return std::tie(group_rank, group, pois, fires, obstacles, planner_rank, planner, preset_rank, planner_preset);
  }
  bool operator<(const RowKey& o) const { return tie() < o.tie(); }
};

RowKey row_key(const ResultRecord& r, const PlannerRegistry& registry) {
  RowKey k{};
  const Preset* preset = find_preset(r.id.preset);
  k.group_rank = preset ? preset->side : 1 << 20;
  k.group = r.id.preset.empty() ? r.id.scenario_file : r.id.preset;
  if (!r.id.preset.empty()) {
    k.pois = -r.id.configuration.pois;
    k.fires = -r.id.configuration.fires;
    k.obstacles = -r.id.configuration.obstacles;
  }
  const auto planners = registry.all();
  k.planner_rank = static_cast<int>(planners.size());
  k.planner = r.id.planner;
  k.preset_rank = 1 << 20;
  k.planner_preset = r.id.planner_preset;
  for (std::size_t i = 0; i < planners.size(); ++i) {
    if (planners[i].name != r.id.planner) continue;
    k.planner_rank = static_cast<int>(i);
    const auto& presets = planners[i].presets;
    const auto p = std::find_if(presets.begin(), presets.end(),
                                [&](const PlannerPreset& preset) { return preset.name == r.id.planner_preset; });
    if (p != presets.end()) k.preset_rank = static_cast<int>(p - presets.begin());
  }
  return k;
}

std::string display_preset(const std::string& preset) {
  const Preset* p = find_preset(preset);
  if (!p) return preset;
  // As Table IV writes it: "Forest 8 (8x8)".
  return fmt::format("Forest {} ({}x{})", p->side, p->side, p->side);
}

std::string cell(const MeanStd& m) { return fmt::format("{:.3f} ± {:.3f}", m.mean, m.std); }

}  // namespace

Table4 make_table4(std::span<const ResultRecord> records, const PlannerRegistry& registry) {
  Table4 table;
  table.jobs = records.size();
  std::set<std::string> programs;
  struct Series {
    const ResultRecord* first = nullptr;
    std::vector<const ResultRecord*> runs;
  };
  std::map<RowKey, Series> rows;
  for (const ResultRecord& r : records) {
    programs.insert(r.program);
    Series& s = rows[row_key(r, registry)];
    if (!s.first) s.first = &r;
    s.runs.push_back(&r);
  }
  table.programs.assign(programs.begin(), programs.end());
  for (auto& [key, s] : rows) {
    std::sort(s.runs.begin(), s.runs.end(),
              [](const ResultRecord* a, const ResultRecord* b) { return a->id.seed < b->id.seed; });
    Table4Row row;
    const JobIdentity& id = s.first->id;
    row.preset = id.preset;
    if (!id.preset.empty()) row.configuration = id.configuration;
    row.scenario_file = id.scenario_file;
    row.planner = id.planner;
    row.planner_preset = id.planner_preset;
    row.seeds = static_cast<int>(s.runs.size());
    std::vector<double> energy, safety, coverage;
    for (const ResultRecord* r : s.runs) {
      energy.push_back(r->metrics.energy);
      safety.push_back(r->metrics.safety);
      coverage.push_back(r->metrics.coverage);
      row.returned += r->metrics.returned;
      if (const auto exact = exact_of(*r)) row.exact = row.exact.value_or(0) + *exact;
    }
    row.energy = mean_std(energy);
    row.safety = mean_std(safety);
    row.coverage = mean_std(coverage);
    if (row.planner == "qlearning" && row.configuration) row.paper = paper_table4(row.preset, *row.configuration);
    table.rows.push_back(std::move(row));
  }
  return table;
}

bool several_presets(const Table4& table, const std::string& planner) {
  std::set<std::string> presets;
  for (const Table4Row& r : table.rows)
    if (r.planner == planner) presets.insert(r.planner_preset);
  return presets.size() > 1;
}

std::string table4_markdown(const Table4& table) {
  std::string programs;
  for (const std::string& p : table.programs) programs += (programs.empty() ? "" : ", ") + p;
  std::string out = fmt::format(
      "# Table IV: the performance of each planner\n\n"
      "{} finished jobs in results.jsonl ({}). Each cell is the mean ± the standard deviation over the seeds of "
      "one greedy flight after training: EC energy conservation (Eq. 6), SR safety ratio (Eq. 8), CR coverage ratio; "
      "landed counts the flights that ended on the base. The paper columns are the paper's Table IV (its Q-learning, "
      "50 seeds) beside the qlearning rows; the oracle rows are the ceiling, the best route any planner could fly.\n\n",
      table.jobs, programs.empty() ? "no program" : programs);
  out +=
      "| Environment | PoI, fires, obstacles | planner | preset | seeds | EC | SR | CR | landed | paper EC | paper SR "
      "| paper CR | note |\n"
      "|---|---|---|---|---:|---|---|---|---:|---:|---:|---:|---|\n";
  std::string last_group, last_configuration;
  for (const Table4Row& r : table.rows) {
    // As in the paper, a block names its environment and configuration once.
    const std::string group = r.preset.empty() ? r.scenario_file : display_preset(r.preset);
    const std::string configuration = r.configuration ? fmt::format("{}, {}, {}", r.configuration->pois,
                                                                    r.configuration->fires, r.configuration->obstacles)
                                                      : "";
    const bool new_group = group != last_group;
    const bool new_block = new_group || configuration != last_configuration;
    std::string note;
    if (r.planner == "oracle") note = "ceiling";
    if (r.exact) note += fmt::format("{}exact {} of {}", note.empty() ? "" : "; ", *r.exact, r.seeds);
    const auto paper = [&](double PaperRow::*m) { return r.paper ? fmt::format("{:.2f}", (*r.paper).*m) : ""; };
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", new_group ? group : "",
                       new_block ? configuration : "", r.planner, r.planner_preset, r.seeds, cell(r.energy),
                       cell(r.safety), cell(r.coverage), r.returned, paper(&PaperRow::energy), paper(&PaperRow::safety),
                       paper(&PaperRow::coverage), note);
    last_group = group;
    last_configuration = configuration;
  }
  return out;
}

std::string table4_csv(const Table4& table) {
  std::string out =
      "preset,pois,fires,obstacles,scenario_file,planner,planner_preset,seeds,energy_mean,energy_std,safety_mean,"
      "safety_std,coverage_mean,coverage_std,returned,exact,paper_energy,paper_safety,paper_coverage\n";
  const auto quoted = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  for (const Table4Row& r : table.rows) {
    const auto count = [&](int Configuration::*m) {
      return r.configuration ? fmt::format("{}", (*r.configuration).*m) : "";
    };
    const auto paper = [&](double PaperRow::*m) { return r.paper ? fmt::format("{}", (*r.paper).*m) : ""; };
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", quoted(r.preset),
                       count(&Configuration::pois), count(&Configuration::fires), count(&Configuration::obstacles),
                       quoted(r.scenario_file), quoted(r.planner), quoted(r.planner_preset), r.seeds, r.energy.mean,
                       r.energy.std, r.safety.mean, r.safety.std, r.coverage.mean, r.coverage.std, r.returned,
                       r.exact ? fmt::format("{}", *r.exact) : "", paper(&PaperRow::energy), paper(&PaperRow::safety),
                       paper(&PaperRow::coverage));
  }
  return out;
}

}  // namespace farlab::experiment
