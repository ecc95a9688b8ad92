#include "experiment/table4.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <tuple>

#include "experiment/ceiling.h"

namespace farlab::experiment {

namespace {

// Where a record's row sorts; the position of a planner and preset in the registry, names after.
struct RowKey {
  int group_rank;  // preset side; scenario files after every preset
  std::string group;
  int pois, fires, obstacles;  // negated: the hardest configuration first
  int fleet;                   // each fleet size a set of rows, the lone UAV's first
  int planner_rank;
  std::string planner;
  int preset_rank;
  std::string planner_preset;
  bool fresh_fire;
  bool unshielded;
  auto tie() const {
    return std::tie(group_rank, group, pois, fires, obstacles, fleet, planner_rank, planner, preset_rank,
                    planner_preset, fresh_fire, unshielded);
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
  k.fresh_fire = r.id.fresh_fire;
  k.unshielded = !r.id.shield;
  k.fleet = r.id.fleet;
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

// A row's environment and configuration as the tables write them: "Forest 8 (8x8)", "16, 8, 4".
std::string group_text(const Table4Row& r) { return r.preset.empty() ? r.scenario_file : display_preset(r.preset); }
std::string configuration_text(const Table4Row& r) {
  return r.configuration
             ? fmt::format("{}, {}, {}", r.configuration->pois, r.configuration->fires, r.configuration->obstacles)
             : "";
}

std::string cell(const MeanStd& m) { return fmt::format("{:.3f} ± {:.3f}", m.mean, m.std); }
std::string count_cell(const MeanStd& m) { return fmt::format("{:.2f} ± {:.2f}", m.mean, m.std); }

// The PoIs of a record's field (SPEC section 7 counts them at the start).
int pois_of(const ResultRecord& r) {
  int pois = 0;
  for (const StartRiskOutcome& o : r.start_risk) pois += o.pois;
  return pois;
}

// One seed's flights on unseen fires, and the PoIs of its field.
struct SeedFlights {
  const UnseenFlights* flights;
  int pois;
};

// Every flight of the seeds, pooled exactly from each seed's count, mean and std.
MeanStd pooled(const std::vector<SeedFlights>& seeds, const std::function<MeanStd(const SeedFlights&)>& metric) {
  double n = 0, sum = 0;
  for (const SeedFlights& s : seeds) {
    n += s.flights->count;
    sum += s.flights->count * metric(s).mean;
  }
  const double mean = sum / n;
  double squares = 0;
  for (const SeedFlights& s : seeds) {
    const MeanStd m = metric(s);
    squares += (s.flights->count - 1) * m.std * m.std + s.flights->count * (m.mean - mean) * (m.mean - mean);
  }
  return {mean, n > 1 ? std::sqrt(squares / (n - 1)) : 0.0};
}

UnseenColumns unseen_columns(const std::vector<SeedFlights>& seeds) {
  UnseenColumns u;
  for (const SeedFlights& s : seeds) {
    u.flights += s.flights->count;
    u.returned += s.flights->returned;
  }
  const auto of = [&](MeanStd UnseenFlights::*metric) {
    return pooled(seeds, [metric](const SeedFlights& s) { return (*s.flights).*metric; });
  };
  // Coverage is rescued over the field's PoIs.
  u.rescued = pooled(seeds, [](const SeedFlights& s) {
    return MeanStd{s.flights->coverage.mean * s.pois, s.flights->coverage.std * s.pois};
  });
  u.coverage = of(&UnseenFlights::coverage);
  u.lost = of(&UnseenFlights::lost);
  u.safety = of(&UnseenFlights::safety);
  u.energy = of(&UnseenFlights::energy);
  return u;
}

// The row's flights beside the ceiling on the same realisations: the flights of the lines that hold both.
void add_ceiling_share(UnseenColumns& u, const std::vector<const ResultRecord*>& runs) {
  double rescued = 0, ceiling = 0;
  std::vector<double> foresight;
  for (const ResultRecord* r : runs) {
    if (!r->unseen || !r->ceiling) continue;
    const std::vector<int>& own = r->unseen->rescued;
    const std::vector<int>& best = r->ceiling->flights.rescued;
    if (own.size() != best.size()) continue;
    for (std::size_t i = 0; i < own.size(); ++i) {
      rescued += own[i];
      ceiling += best[i];
      foresight.push_back(best[i] - own[i]);
    }
  }
  if (foresight.empty()) return;
  if (ceiling > 0) u.ceiling_share = rescued / ceiling;
  u.foresight = mean_std(foresight);
}

DynamicColumns dynamic_columns(const std::vector<const ResultRecord*>& runs) {
  DynamicColumns d;
  d.dynamics = *runs.front()->dynamics;
  d.dynamics.seed = 0;
  std::vector<double> rescued, lost;
  std::array<std::vector<double>, kRiskCount> rescued_by, lost_by;
  for (const ResultRecord* r : runs) {
    int visited = 0;
    for (int v : r->metrics.visited) visited += v;
    rescued.push_back(visited);
    lost.push_back(r->metrics.lost);
    d.rescued_by_seed.emplace_back(r->id.seed, visited);
    for (int k = 0; k < kRiskCount; ++k) {
      d.pois_by_start[k] += r->start_risk[k].pois / static_cast<double>(runs.size());
      rescued_by[k].push_back(r->start_risk[k].rescued);
      lost_by[k].push_back(r->start_risk[k].lost);
    }
  }
  d.rescued = mean_std(rescued);
  d.lost = mean_std(lost);
  for (int k = 0; k < kRiskCount; ++k) {
    d.rescued_by_start[k] = mean_std(rescued_by[k]);
    d.lost_by_start[k] = mean_std(lost_by[k]);
  }
  if (std::all_of(runs.begin(), runs.end(), [](const ResultRecord* r) { return r->unseen.has_value(); })) {
    std::vector<SeedFlights> seeds;
    for (const ResultRecord* r : runs) seeds.push_back({&*r->unseen, pois_of(*r)});
    d.unseen = unseen_columns(seeds);
    add_ceiling_share(*d.unseen, runs);
  }
  return d;
}

// Each field's ceiling on unseen fires, seed by seed from the first line of that seed that holds
// it (every line of a field and seed holds the same); `records` in the order of the rows.
std::vector<CeilingColumns> unseen_ceilings(const std::vector<const ResultRecord*>& records) {
  std::vector<CeilingColumns> out;
  std::vector<std::map<std::uint64_t, const ResultRecord*>> by_seed;
  for (const ResultRecord* r : records) {
    if (!r->ceiling) continue;
    const std::optional<Configuration> configuration =
        r->id.preset.empty() ? std::nullopt : std::optional(r->id.configuration);
    const std::string& group = r->id.preset.empty() ? r->id.scenario_file : r->id.preset;
    auto at = std::find_if(out.begin(), out.end(), [&](const CeilingColumns& c) {
      return c.group == group && c.configuration == configuration && c.fleet == r->id.fleet;
    });
    if (at == out.end()) {
      at = out.insert(out.end(), CeilingColumns{group, configuration, r->id.fleet, 0, 0, {}});
      by_seed.emplace_back();
    }
    by_seed[static_cast<std::size_t>(at - out.begin())].emplace(r->id.seed, r);
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::vector<SeedFlights> seeds;
    for (const auto& [seed, r] : by_seed[i]) {
      seeds.push_back({&r->ceiling->flights, pois_of(*r)});
      out[i].exact += r->ceiling->exact;
    }
    out[i].seeds = static_cast<int>(seeds.size());
    out[i].flights = unseen_columns(seeds);
  }
  return out;
}

// Each row's gap to the ceiling of its field, seed by seed: the row of the oracle's default
// preset (the clairvoyant best flight); its other presets (replan, priority) get a gap too.
void add_oracle_gaps(Table4& table, const PlannerRegistry& registry) {
  for (Table4Row& row : table.rows)
    if (row.dynamic && is_ceiling(registry, row.planner, row.planner_preset) && !row.fresh_fire)
      row.dynamic->ceiling = true;
  for (Table4Row& row : table.rows) {
    if (!row.dynamic || row.dynamic->ceiling) continue;
    const auto oracle = std::find_if(table.rows.begin(), table.rows.end(), [&](const Table4Row& o) {
      return o.dynamic && o.dynamic->ceiling && o.group() == row.group() && o.configuration == row.configuration &&
             o.fleet == row.fleet;
    });
    if (oracle == table.rows.end()) continue;
    std::vector<double> gaps;
    for (const auto& [seed, rescued] : row.dynamic->rescued_by_seed)
      for (const auto& [oracle_seed, oracle_rescued] : oracle->dynamic->rescued_by_seed)
        if (seed == oracle_seed) gaps.push_back(oracle_rescued - rescued);
    if (!gaps.empty()) row.dynamic->oracle_gap = mean_std(gaps);
  }
}

// A static field of a row, whoever flew it.
using FieldOfSeed = std::tuple<std::string, int, int, int, std::uint64_t>;
FieldOfSeed field_of_seed(const ResultRecord& r) {
  return {r.id.preset.empty() ? r.id.scenario_file : r.id.preset, r.id.configuration.pois, r.id.configuration.fires,
          r.id.configuration.obstacles, r.id.seed};
}

// The oracle best row's EC on each static field it flew.
std::map<FieldOfSeed, double> oracle_energies(std::span<const ResultRecord> records, const PlannerRegistry& registry) {
  std::map<FieldOfSeed, double> out;
  for (const ResultRecord& r : records)
    if (!r.dynamics && is_ceiling(registry, r.id.planner, r.id.planner_preset))
      out.try_emplace(field_of_seed(r), r.metrics.energy);
  return out;
}

// A row beside both optima, from its lines in seed order; none without a best return in them.
std::optional<OptimaColumns> optima_columns(const std::vector<const ResultRecord*>& runs,
                                            const std::map<FieldOfSeed, double>& oracle) {
  OptimaColumns o;
  double energy = 0, best_energy = 0, reward = 0, best_reward = 0, oracle_row = 0, oracle_energy = 0;
  for (const ResultRecord* r : runs) {
    if (const auto at = oracle.find(field_of_seed(*r)); at != oracle.end()) {
      oracle_row += r->metrics.energy;
      oracle_energy += at->second;
    }
    if (!r->best_return) continue;
    const BestReturn& best = *r->best_return;
    ++o.fields;
    o.exact += best.exact;
    energy += r->metrics.energy;
    best_energy += best.energy;
    reward += r->metrics.reward;
    best_reward += best.reward;
    if (best.reward > 0 &&
        (!o.worst_return_of_best_return || r->metrics.reward / best.reward < *o.worst_return_of_best_return)) {
      o.worst_return_of_best_return = r->metrics.reward / best.reward;
      o.worst_seed = r->id.seed;
    }
  }
  if (o.fields == 0) return std::nullopt;
  if (oracle_energy > 0) o.energy_of_oracle = oracle_row / oracle_energy;
  o.energy_of_best_return = best_energy > 0 ? energy / best_energy : 0;
  o.return_of_best_return = best_reward > 0 ? reward / best_reward : 0;
  return o;
}

// A row's flights against their fields' exact fronts; none unless every seed's line places its flight.
std::optional<FrontColumns> front_columns(const std::vector<const ResultRecord*>& runs) {
  if (!std::all_of(runs.begin(), runs.end(), [](const ResultRecord* r) { return r->front.has_value(); }))
    return std::nullopt;
  FrontColumns f;
  std::vector<double> ratios;
  for (const ResultRecord* r : runs) {
    ++f.flights;
    f.on_front += r->front->on_front;
    if (r->front->hypervolume_ratio) ratios.push_back(*r->front->hypervolume_ratio);
  }
  f.ratio_flights = static_cast<int>(ratios.size());
  if (!ratios.empty()) f.hypervolume_ratio = mean_std(ratios);
  return f;
}

FleetColumns fleet_columns(const std::vector<const ResultRecord*>& runs) {
  std::vector<double> rescued, lost, makespan, landed;
  for (const ResultRecord* r : runs) {
    rescued.push_back(r->fleet->rescued());
    lost.push_back(r->metrics.lost);
    makespan.push_back(r->metrics.steps);
    landed.push_back(r->fleet->landed);
  }
  return {mean_std(rescued), mean_std(lost), mean_std(makespan), mean_std(landed)};
}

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
  const std::map<FieldOfSeed, double> oracle = oracle_energies(records, registry);
  for (const ResultRecord& r : records) {
    programs.insert(r.program);
    Series& s = rows[row_key(r, registry)];
    if (!s.first) s.first = &r;
    s.runs.push_back(&r);
  }
  table.programs.assign(programs.begin(), programs.end());
  std::vector<const ResultRecord*> in_row_order;
  for (auto& [key, s] : rows) {
    std::sort(s.runs.begin(), s.runs.end(),
              [](const ResultRecord* a, const ResultRecord* b) { return a->id.seed < b->id.seed; });
    in_row_order.insert(in_row_order.end(), s.runs.begin(), s.runs.end());
    Table4Row row;
    const JobIdentity& id = s.first->id;
    row.preset = id.preset;
    if (!id.preset.empty()) row.configuration = id.configuration;
    row.scenario_file = id.scenario_file;
    row.planner = id.planner;
    row.planner_preset = id.planner_preset;
    row.fresh_fire = id.fresh_fire;
    row.shield = id.shield;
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
    if (std::all_of(s.runs.begin(), s.runs.end(), [](const ResultRecord* r) { return r->dynamics.has_value(); }))
      row.dynamic = dynamic_columns(s.runs);
    else
      row.optima = optima_columns(s.runs, oracle);
    row.front = front_columns(s.runs);
    row.fleet = id.fleet;
    if (std::all_of(s.runs.begin(), s.runs.end(), [](const ResultRecord* r) { return r->fleet.has_value(); }))
      row.fleet_columns = fleet_columns(s.runs);
    table.rows.push_back(std::move(row));
  }
  add_oracle_gaps(table, registry);
  table.ceilings = unseen_ceilings(in_row_order);
  return table;
}

bool several_presets(const Table4& table, const std::string& planner) {
  std::set<std::string> presets;
  for (const Table4Row& r : table.rows)
    if (r.planner == planner) presets.insert(r.preset_label());
  return presets.size() > 1;
}

std::string planner_label(const Table4Row& row) {
  return row.dynamic && row.dynamic->ceiling ? "oracle (clairvoyant ceiling)" : row.planner;
}

namespace {

// The rows against both optima, where the lines hold the best return; empty elsewhere.
std::string optima_markdown(const Table4& table) {
  if (std::none_of(table.rows.begin(), table.rows.end(), [](const Table4Row& r) { return r.optima.has_value(); }))
    return "";
  std::string out =
      "\n## Against both optima\n\n"
      "SPEC section 12: the oracle's `best` flight rescues the most PoIs in the fewest steps (the ceiling of CR and "
      "EC), the best return (the oracle's `return` preset, on the same field) earns the most of Eqs. 10-14, and "
      "Eq. 13 may make that a longer flight. Each ratio is the row's sum over the fields both flew by the "
      "reference's; the worst field is the lowest return over its best return.\n\n"
      "| Environment | PoI, fires, obstacles | planner | preset | fields | EC / oracle EC | EC / best return's EC | "
      "return / best return | worst field | best return proven |\n"
      "|---|---|---|---|---:|---:|---:|---:|---|---:|\n";
  std::string last_group, last_configuration;
  for (const Table4Row& r : table.rows) {
    if (!r.optima) continue;
    const OptimaColumns& o = *r.optima;
    const std::string group = group_text(r), configuration = configuration_text(r);
    const bool new_group = group != last_group;
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {:.4f} | {:.4f} | {} | {} of {} |\n", new_group ? group : "",
                       new_group || configuration != last_configuration ? configuration : "", planner_label(r),
                       r.preset_label(), o.fields, o.energy_of_oracle ? fmt::format("{:.4f}", *o.energy_of_oracle) : "",
                       o.energy_of_best_return, o.return_of_best_return,
                       o.worst_return_of_best_return
                           ? fmt::format("{:.4f} (seed {})", *o.worst_return_of_best_return, o.worst_seed)
                           : "",
                       o.exact, o.fields);
    last_group = group;
    last_configuration = configuration;
  }
  return out;
}

}  // namespace

std::string table4_markdown(const Table4& table) {
  std::string programs;
  for (const std::string& p : table.programs) programs += (programs.empty() ? "" : ", ") + p;
  const bool dynamic = std::any_of(table.rows.begin(), table.rows.end(), [](const Table4Row& r) { return r.dynamic; });
  std::string out = fmt::format(
      "# Table IV: the performance of each planner\n\n"
      "{} finished jobs in results.jsonl ({}). Each cell is the mean ± the standard deviation over the seeds of "
      "one greedy flight after training: EC energy conservation (Eq. 6), SR safety ratio (Eq. 8), CR coverage ratio; "
      "landed counts the flights that ended on the base. The paper columns are the paper's Table IV (its Q-learning, "
      "50 seeds) beside the qlearning rows; {}.\n\n",
      table.jobs, programs.empty() ? "no program" : programs,
      dynamic ? "on spreading fire the oracle's best preset is the clairvoyant ceiling (it plans with the fire's "
                "realisation, which no crew knows) and its other presets plan without a forecast"
              : "the oracle rows are the ceiling, the best route any planner could fly");
  out +=
      "| Environment | PoI, fires, obstacles | planner | preset | seeds | EC | SR | CR | landed | paper EC | paper SR "
      "| paper CR | note |\n"
      "|---|---|---|---|---:|---|---|---|---:|---:|---:|---:|---|\n";
  std::string last_group, last_configuration;
  for (const Table4Row& r : table.rows) {
    // As in the paper, a block names its environment and configuration once.
    const std::string group = group_text(r);
    const std::string configuration = configuration_text(r);
    const bool new_group = group != last_group;
    const bool new_block = new_group || configuration != last_configuration;
    std::string note;
    if (r.dynamic ? r.dynamic->ceiling : r.planner == kCeilingPlanner)
      note = r.dynamic ? "clairvoyant ceiling" : "ceiling";
    if (r.exact) note += fmt::format("{}exact {} of {}", note.empty() ? "" : "; ", *r.exact, r.seeds);
    const auto paper = [&](double PaperRow::*m) { return r.paper ? fmt::format("{:.2f}", (*r.paper).*m) : ""; };
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", new_group ? group : "",
                       new_block ? configuration : "", planner_label(r), r.preset_label(), r.seeds, cell(r.energy),
                       cell(r.safety), cell(r.coverage), r.returned, paper(&PaperRow::energy), paper(&PaperRow::safety),
                       paper(&PaperRow::coverage), note);
    last_group = group;
    last_configuration = configuration;
  }
  out += optima_markdown(table);
  return out;
}

// The policies on fires they never saw, each field's rows then its clairvoyant ceiling's.
std::string unseen_markdown(const Table4& table) {
  std::string out =
      "## On fires never seen\n\n"
      "Each trained policy flown closed-loop on realisations of its field's fire it never trained on (fire seeds "
      "s + 1, s + 2, ...), and on each of those realisations the clairvoyant ceiling: the oracle's flight planned "
      "with that realisation, the best flight that lands (exact as the last column says). Mean ± std over every "
      "flight of every seed; rescued and lost count PoIs, landed the flights that ended on the base. The share of "
      "the ceiling is the policy's mean rescued over the ceiling's on the same realisations; the value of foresight "
      "is the ceiling's rescued minus the policy's, flight by flight. A flight that never comes back may rescue "
      "more than the ceiling.\n\n"
      "| Environment | PoI, fires, obstacles | planner | preset | flights | rescued | lost | landed | share of the "
      "ceiling | value of foresight | CR | SR | EC | note |\n"
      "|---|---|---|---|---:|---|---|---:|---:|---|---|---|---|---|\n";
  const auto line = [&](bool new_block, const std::string& group, const std::string& configuration,
                        const std::string& planner, const std::string& preset, const UnseenColumns& u,
                        const std::string& share, const std::string& note) {
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {:.0f} % | {} | {} | {} | {} | {} | {} |\n",
                       new_block ? group : "", new_block ? configuration : "", planner, preset, u.flights,
                       count_cell(u.rescued), count_cell(u.lost), 100.0 * u.returned / std::max(1, u.flights), share,
                       u.foresight ? count_cell(*u.foresight) : "", cell(u.coverage), cell(u.safety), cell(u.energy),
                       note);
  };
  const auto ceiling_of = [&](const Table4Row& r) {
    return std::find_if(table.ceilings.begin(), table.ceilings.end(), [&](const CeilingColumns& c) {
      return c.group == r.group() && c.configuration == r.configuration && c.fleet == r.fleet;
    });
  };
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const Table4Row& r = table.rows[i];
    const auto same_field = [&](const Table4Row& o) {
      return o.group() == r.group() && o.configuration == r.configuration && o.fleet == r.fleet;
    };
    const bool first = i == 0 || !same_field(table.rows[i - 1]);
    const bool last = i + 1 == table.rows.size() || !same_field(table.rows[i + 1]);
    if (r.dynamic && r.dynamic->unseen) {
      const UnseenColumns& u = *r.dynamic->unseen;
      line(first, group_text(r), configuration_text(r), r.planner, r.preset_label(), u,
           u.ceiling_share ? fmt::format("{:.0f} %", 100.0 * *u.ceiling_share) : "", "");
    }
    if (const auto c = ceiling_of(r); last && c != table.ceilings.end())
      line(false, "", "", "clairvoyant ceiling", "oracle (best)", c->flights, "100 %",
           fmt::format("exact {} of {} seeds", c->exact, c->seeds));
  }
  return out;
}

std::string dynamic_markdown(const Table4& table) {
  const auto first = std::find_if(table.rows.begin(), table.rows.end(), [](const Table4Row& r) { return r.dynamic; });
  if (first == table.rows.end()) return "";
  const Dynamics& d = first->dynamic->dynamics;
  std::string out = fmt::format(
      "# Table IV on spreading fire\n\n"
      "The fire spreads every {} steps with p_burn {}, the wind blowing to {} at {} m/s{}; each field's fire seed is "
      "its job's seed.\n\n",
      d.every, d.p_burn, wind_name(d.wind_to), d.wind_speed, d.flee ? ", PoIs fleeing the fire" : "");
  if (!table.ceilings.empty() || std::any_of(table.rows.begin(), table.rows.end(),
                                             [](const Table4Row& r) { return r.dynamic && r.dynamic->unseen; }))
    out += unseen_markdown(table) + "\n";
  out +=
      "## On the fire it trained on\n\n"
      "Each cell is the mean ± the standard deviation over the seeds of one greedy flight after training on the "
      "field's own fire (or planned for it). Rescued and lost count PoIs; HR, MR and LR group the PoIs by the class "
      "they had at the start (rescued / lost, of the mean number there were). The gap is the clairvoyant ceiling's "
      "rescued minus the row's, seed by seed: what knowing the fire's future is worth on the fire trained on. The "
      "ceiling is the best flight that lands on the base, so a flight that never comes back may rescue more (a "
      "negative gap); its lost count covers the whole flight, so a long flight loses more to the fire.\n\n";
  out +=
      "| Environment | PoI, fires, obstacles | planner | preset | seeds | rescued | lost | CR | SR | EC | HR | MR | LR "
      "| gap to the clairvoyant ceiling |\n"
      "|---|---|---|---|---:|---|---|---|---|---|---|---|---|---|\n";
  std::string last_block;
  for (const Table4Row& r : table.rows) {
    if (!r.dynamic) continue;
    const DynamicColumns& c = *r.dynamic;
    const std::string group = group_text(r);
    const std::string configuration = configuration_text(r);
    const bool new_block = group + configuration != last_block;
    last_block = group + configuration;
    const auto by_class = [&](Risk k) {
      const int i = static_cast<int>(k);
      return fmt::format("{:.1f} / {:.1f} of {:.1f}", c.rescued_by_start[i].mean, c.lost_by_start[i].mean,
                         c.pois_by_start[i]);
    };
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                       new_block ? group : "", new_block ? configuration : "", planner_label(r), r.preset_label(),
                       r.seeds, count_cell(c.rescued), count_cell(c.lost), cell(r.coverage), cell(r.safety),
                       cell(r.energy), by_class(Risk::High), by_class(Risk::Moderate), by_class(Risk::Low),
                       c.ceiling      ? "clairvoyant ceiling"
                       : c.oracle_gap ? count_cell(*c.oracle_gap)
                                      : "");
  }
  return out;
}

std::string front_markdown(const Table4& table) {
  if (std::none_of(table.rows.begin(), table.rows.end(), [](const Table4Row& r) { return r.front; })) return "";
  std::string out =
      "# The flights against the exact front\n\n"
      "On each static field with at most 16 PoIs a landing flight can reach, the exact front of (CR, EC, hr_first) "
      "(SPEC section 12; docs/objectives.md), computed once per field. On front: the seeds whose greedy flight no "
      "landing flight dominates. HV ratio: the mean ± std over the seeds of the flight's hypervolume over its "
      "front's, every objective maximised against the reference point CR 0, EC 0, hr_first = the longest landing "
      "flight (182 steps on a 10-unit battery); a flight that visits no HR PoI, or does not land, spans none.\n\n"
      "| Environment | PoI, fires, obstacles | planner | preset | seeds | on front | HV ratio |\n"
      "|---|---|---|---|---:|---:|---|\n";
  std::string last_block;
  for (const Table4Row& r : table.rows) {
    if (!r.front) continue;
    const FrontColumns& f = *r.front;
    const std::string group = group_text(r);
    const std::string configuration = configuration_text(r);
    const bool new_block = group + configuration != last_block;
    last_block = group + configuration;
    out += fmt::format("| {} | {} | {} | {} | {} | {:.0f} % | {} |\n", new_block ? group : "",
                       new_block ? configuration : "", planner_label(r), r.preset_label(), r.seeds,
                       100.0 * f.on_front / f.flights, f.ratio_flights > 0 ? cell(f.hypervolume_ratio) : "");
  }
  return out;
}

namespace {

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string table4_csv(const Table4& table) {
  std::string out =
      "preset,pois,fires,obstacles,scenario_file,planner,planner_preset,seeds,energy_mean,energy_std,safety_mean,"
      "safety_std,coverage_mean,coverage_std,returned,exact,paper_energy,paper_safety,paper_coverage,fresh_fire,"
      "rescued_mean,rescued_std,lost_mean,lost_std,oracle_gap_mean,oracle_gap_std,unseen_flights,"
      "unseen_coverage_mean,unseen_coverage_std,unseen_lost_mean,unseen_lost_std,unseen_rescued_mean,"
      "unseen_rescued_std,unseen_returned,ceiling_share,foresight_mean,foresight_std,energy_of_oracle,"
      "best_return_fields,best_return_exact,energy_of_best_return,return_of_best_return,worst_return_of_best_return,"
      "worst_seed";
  const bool fleets = std::any_of(table.rows.begin(), table.rows.end(), [](const Table4Row& r) { return r.fleet > 0; });
  out += fleets ? ",fleet\n" : "\n";
  for (const Table4Row& r : table.rows) {
    const auto count = [&](int Configuration::*m) {
      return r.configuration ? fmt::format("{}", (*r.configuration).*m) : "";
    };
    const auto paper = [&](double PaperRow::*m) { return r.paper ? fmt::format("{}", (*r.paper).*m) : ""; };
    // The dynamic columns are empty on a static row.
    std::string dynamic = r.fresh_fire ? "true" : "false";
    const auto pair = [](const std::optional<MeanStd>& m) {
      return m ? fmt::format(",{},{}", m->mean, m->std) : std::string(",,");
    };
    const DynamicColumns* c = r.dynamic ? &*r.dynamic : nullptr;
    const UnseenColumns* u = c && c->unseen ? &*c->unseen : nullptr;
    dynamic += pair(c ? std::optional(c->rescued) : std::nullopt) + pair(c ? std::optional(c->lost) : std::nullopt) +
               pair(c ? c->oracle_gap : std::nullopt) + (u ? fmt::format(",{}", u->flights) : ",") +
               pair(u ? std::optional(u->coverage) : std::nullopt) + pair(u ? std::optional(u->lost) : std::nullopt) +
               pair(u ? std::optional(u->rescued) : std::nullopt) + (u ? fmt::format(",{}", u->returned) : ",") +
               (u && u->ceiling_share ? fmt::format(",{}", *u->ceiling_share) : ",") +
               pair(u ? u->foresight : std::nullopt);
    std::string optima = ",,,,,,,";
    if (const OptimaColumns* o = r.optima ? &*r.optima : nullptr)
      optima = fmt::format(",{},{},{},{},{},{},{}", o->energy_of_oracle ? fmt::format("{}", *o->energy_of_oracle) : "",
                           o->fields, o->exact, o->energy_of_best_return, o->return_of_best_return,
                           o->worst_return_of_best_return ? fmt::format("{}", *o->worst_return_of_best_return) : "",
                           o->worst_return_of_best_return ? fmt::format("{}", o->worst_seed) : "");
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}{}\n", quoted(r.preset),
                       count(&Configuration::pois), count(&Configuration::fires), count(&Configuration::obstacles),
                       quoted(r.scenario_file), quoted(r.planner), quoted(r.planner_preset), r.seeds, r.energy.mean,
                       r.energy.std, r.safety.mean, r.safety.std, r.coverage.mean, r.coverage.std, r.returned,
                       r.exact ? fmt::format("{}", *r.exact) : "", paper(&PaperRow::energy), paper(&PaperRow::safety),
                       paper(&PaperRow::coverage), dynamic + optima, fleets ? fmt::format(",{}", r.fleet) : "");
  }
  return out;
}

namespace {

// The fleet sizes of the table's fleet rows, smallest first.
std::vector<int> fleet_sizes(const Table4& table) {
  std::set<int> sizes;
  for (const Table4Row& r : table.rows)
    if (r.fleet_columns) sizes.insert(r.fleet);
  return {sizes.begin(), sizes.end()};
}

}  // namespace

std::string fleet_markdown(const Table4& table) {
  const std::vector<int> sizes = fleet_sizes(table);
  if (sizes.empty()) return "";
  std::string out =
      "# Fleets\n\n"
      "SPEC section 10: K UAVs from one base, each with its own battery, flying the planner's greedy fleet episode "
      "(docs/fleets.md: the oracle plans the fleet's flight; a learner flies one learner per UAV, each on its share of the PoIs). Per fleet size, the mean ± std over "
      "the seeds of PoIs rescued (by any UAV) and lost, the makespan (joint steps until the last UAV is done), EC "
      "(the mean over the UAVs) and the UAVs landed on the base.\n\n"
      "| Environment | PoI, fires, obstacles | planner | preset |";
  std::string rule = "|---|---|---|---|";
  for (int k : sizes) {
    out += fmt::format(" {0} UAVs: seeds | {0}: rescued | {0}: lost | {0}: makespan | {0}: EC | {0}: landed |", k);
    rule += "---:|---|---|---|---|---|";
  }
  out += "\n" + rule + "\n";
  // A line per field, planner and preset, in the table's order; its fleet rows by size.
  std::vector<std::vector<const Table4Row*>> lines;
  for (const Table4Row& r : table.rows) {
    if (!r.fleet_columns) continue;
    const auto same = [&](const std::vector<const Table4Row*>& line) {
      const Table4Row& o = *line.front();
      return o.group() == r.group() && o.configuration == r.configuration && o.planner == r.planner &&
             o.preset_label(false) == r.preset_label(false);
    };
    const auto at = std::find_if(lines.begin(), lines.end(), same);
    if (at == lines.end())
      lines.push_back({&r});
    else
      at->push_back(&r);
  }
  std::string last_block;
  for (const auto& line : lines) {
    const Table4Row& first = *line.front();
    const std::string block = group_text(first) + configuration_text(first);
    const bool new_block = block != last_block;
    last_block = block;
    out += fmt::format("| {} | {} | {} | {} |", new_block ? group_text(first) : "",
                       new_block ? configuration_text(first) : "", planner_label(first), first.preset_label(false));
    for (int k : sizes) {
      const auto r = std::find_if(line.begin(), line.end(), [&](const Table4Row* r) { return r->fleet == k; });
      if (r == line.end()) {
        out += " | | | | | |";
        continue;
      }
      const FleetColumns& f = *(*r)->fleet_columns;
      out += fmt::format(" {} | {} | {} | {} | {} | {} |", (*r)->seeds, count_cell(f.rescued), count_cell(f.lost),
                         count_cell(f.makespan), cell((*r)->energy), count_cell(f.landed));
    }
    out += "\n";
  }
  return out;
}

std::string fleet_csv(const Table4& table) {
  if (fleet_sizes(table).empty()) return "";
  std::string out =
      "preset,pois,fires,obstacles,scenario_file,planner,planner_preset,fresh_fire,shield,fleet,seeds,rescued_mean,"
      "rescued_std,lost_mean,lost_std,makespan_mean,makespan_std,energy_mean,energy_std,landed_mean,landed_std,"
      "returned\n";
  for (const Table4Row& r : table.rows) {
    if (!r.fleet_columns) continue;
    const FleetColumns& f = *r.fleet_columns;
    const auto count = [&](int Configuration::*m) {
      return r.configuration ? fmt::format("{}", (*r.configuration).*m) : "";
    };
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", quoted(r.preset),
                       count(&Configuration::pois), count(&Configuration::fires), count(&Configuration::obstacles),
                       quoted(r.scenario_file), quoted(r.planner), quoted(r.planner_preset), r.fresh_fire, r.shield,
                       r.fleet, r.seeds, f.rescued.mean, f.rescued.std, f.lost.mean, f.lost.std, f.makespan.mean,
                       f.makespan.std, r.energy.mean, r.energy.std, f.landed.mean, f.landed.std, r.returned);
  }
  return out;
}

}  // namespace farlab::experiment
