#include "experiment/result_record.h"

#include <fmt/format.h>

#include <array>

#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"

namespace farlab::experiment {

namespace {

using nlohmann::ordered_json;

constexpr std::array<std::string_view, 36> kKnownKeys = {
    "format",     "program",        "preset",  "configuration", "scenario_file",    "scenario",         "seed",
    "planner",    "planner_preset", "budget",  "coverage",      "safety",           "energy",           "steps",
    "collisions", "returned",       "reward",  "reward_parts",  "rescue_step",      "episodes_trained", "train_seconds",
    "host",       "rank",           "summary", "lost",          "visited",          "dynamics",         "fresh_fire",
    "start_risk", "unseen",         "ceiling", "shield",        "shield_overrides", "best_return",      "front",
    "fleet"};

bool known_key(std::string_view key) {
  for (std::string_view k : kKnownKeys)
    if (k == key) return true;
  return false;
}

std::uint64_t read_seed(const JsonField& f) {
  const nlohmann::json& j = f.json();
  if (j.is_number_unsigned()) return j.get<std::uint64_t>();
  if (j.is_number_integer() && j.get<std::int64_t>() >= 0) return static_cast<std::uint64_t>(j.get<std::int64_t>());
  f.fail("must be a whole number, 0 or more, got " + describe_json(j));
}

ordered_json mean_std_json(const MeanStd& m) { return {{"mean", m.mean}, {"std", m.std}}; }

MeanStd read_mean_std(const JsonField& f) { return {f.member("mean").as_number(), f.member("std").as_number()}; }

ordered_json unseen_json(const UnseenFlights& u) {
  return {{"count", u.count},
          {"coverage", mean_std_json(u.coverage)},
          {"lost", mean_std_json(u.lost)},
          {"safety", mean_std_json(u.safety)},
          {"energy", mean_std_json(u.energy)},
          {"returned", u.returned},
          {"rescued", u.rescued},
          {"shield_overrides", u.shield_overrides}};
}

UnseenFlights read_unseen(const JsonField& f) {
  UnseenFlights u;
  u.count = f.member("count").as_int();
  u.coverage = read_mean_std(f.member("coverage"));
  u.lost = read_mean_std(f.member("lost"));
  u.safety = read_mean_std(f.member("safety"));
  u.energy = read_mean_std(f.member("energy"));
  u.returned = f.member("returned").as_int();
  // Lines written before the ceiling have no per-flight counts.
  if (const auto rescued = f.optional_member("rescued"))
    for (std::size_t i = 0; i < rescued->array_size(); ++i) u.rescued.push_back(rescued->element(i).as_int());
  // Lines written before the shield have no overrides.
  if (const auto overrides = f.optional_member("shield_overrides")) u.shield_overrides = overrides->as_int();
  return u;
}

ordered_json fleet_json(const FleetOutcome& f) {
  ordered_json uavs = ordered_json::array();
  for (const UavMetrics& u : f.uavs)
    uavs.push_back({{"steps", u.steps},
                    {"collisions", u.collisions},
                    {"visited", u.visited},
                    {"energy", u.energy},
                    {"returned", u.returned},
                    {"reward", u.reward}});
  return {{"size", f.size}, {"landed", f.landed}, {"uavs", std::move(uavs)}};
}

FleetOutcome read_fleet(const JsonField& f) {
  FleetOutcome out;
  out.size = f.member("size").as_int();
  out.landed = f.member("landed").as_int();
  const JsonField uavs = f.member("uavs");
  for (std::size_t i = 0; i < uavs.array_size(); ++i) {
    const JsonField u = uavs.element(i);
    out.uavs.push_back({u.member("steps").as_int(), u.member("collisions").as_int(), u.member("visited").as_int(),
                        u.member("energy").as_number(), u.member("returned").as_bool(),
                        u.member("reward").as_number()});
  }
  if (out.size < 1 || out.size > kMaxFleet) f.member("size").fail(fmt::format("must be 1 to {}", kMaxFleet));
  if (static_cast<int>(out.uavs.size()) != out.size) uavs.fail(fmt::format("must hold {} UAVs, the size", out.size));
  return out;
}

}  // namespace

int FleetOutcome::rescued() const {
  int n = 0;
  for (const UavMetrics& u : uavs) n += u.visited;
  return n;
}

FleetOutcome fleet_outcome(const FleetMetrics& metrics) {
  return {metrics.size, metrics.landed,
          std::vector<UavMetrics>(metrics.uavs.begin(), metrics.uavs.begin() + metrics.size)};
}

std::string result_line(const ResultRecord& r) {
  ordered_json j;
  j["format"] = kResultFormat;
  j["program"] = r.program;
  if (r.id.preset.empty()) {
    j["scenario_file"] = r.id.scenario_file;
  } else {
    j["preset"] = r.id.preset;
    j["configuration"] = {{"pois", r.id.configuration.pois},
                          {"fires", r.id.configuration.fires},
                          {"obstacles", r.id.configuration.obstacles}};
  }
  j["scenario"] = r.scenario;
  j["seed"] = r.id.seed;
  j["planner"] = r.id.planner;
  j["planner_preset"] = r.id.planner_preset;
  j["budget"] = {{"episodes", r.budget.episodes}, {"seconds", r.budget.seconds}};
  const bool dynamic = r.dynamics.has_value();
  const ordered_json metrics = metrics_to_json(r.metrics, true, dynamic);
  for (const auto& [key, value] : metrics.items()) j[key] = value;
  if (dynamic) {
    j["dynamics"] = dynamics_to_json(*r.dynamics);
    ordered_json start = ordered_json::object();
    for (Risk k : kAllRisks) {
      const StartRiskOutcome& o = r.start_risk[static_cast<int>(k)];
      start[std::string(risk_name(k))] = {{"pois", o.pois}, {"rescued", o.rescued}, {"lost", o.lost}};
    }
    j["start_risk"] = std::move(start);
    j["shield_overrides"] = r.shield_overrides;
  }
  if (r.id.fresh_fire) j["fresh_fire"] = true;
  if (!r.id.shield) j["shield"] = false;
  if (r.unseen) j["unseen"] = unseen_json(*r.unseen);
  if (r.ceiling) {
    j["ceiling"] = unseen_json(r.ceiling->flights);
    j["ceiling"]["exact"] = r.ceiling->exact;
  }
  if (r.best_return)
    j["best_return"] = {
        {"reward", r.best_return->reward}, {"energy", r.best_return->energy}, {"exact", r.best_return->exact}};
  if (r.front) {
    j["front"] = {{"on_front", r.front->on_front}};
    if (r.front->hypervolume_ratio) j["front"]["hypervolume_ratio"] = *r.front->hypervolume_ratio;
  }
  if (r.fleet) j["fleet"] = fleet_json(*r.fleet);
  j["episodes_trained"] = r.episodes_trained;
  j["train_seconds"] = r.train_seconds;
  j["host"] = r.host;
  j["rank"] = r.rank;
  // A planner's facts sit beside its metrics ("exact" for the oracle) unless a name is taken.
  ordered_json nested = ordered_json::object();
  for (const auto& [key, value] : r.summary.items()) {
    if (known_key(key))
      nested[key] = value;
    else
      j[key] = value;
  }
  if (!nested.empty()) j["summary"] = std::move(nested);
  return j.dump() + "\n";
}

ResultRecord record_from_json(const nlohmann::json& line, std::string_view source) {
  const JsonField f(line, source);
  f.require_format(kResultFormat);
  ResultRecord r;
  r.program = f.member("program").as_string();
  if (const auto preset = f.optional_member("preset")) {
    r.id.preset = preset->as_string();
    const JsonField c = f.member("configuration");
    r.id.configuration = {c.member("pois").as_int(), c.member("fires").as_int(), c.member("obstacles").as_int()};
  } else {
    r.id.scenario_file = f.member("scenario_file").as_string();
  }
  r.scenario = f.member("scenario").as_string();
  r.id.seed = read_seed(f.member("seed"));
  r.id.planner = f.member("planner").as_string();
  r.id.planner_preset = f.member("planner_preset").as_string();
  const JsonField budget = f.member("budget");
  r.budget = {budget.member("episodes").as_int(), budget.member("seconds").as_number()};
  Metrics& m = r.metrics;
  m.coverage = f.member("coverage").as_number();
  m.safety = f.member("safety").as_number();
  m.energy = f.member("energy").as_number();
  m.steps = f.member("steps").as_int();
  m.collisions = f.member("collisions").as_int();
  m.returned = f.member("returned").as_bool();
  m.reward = f.member("reward").as_number();
  if (const auto episodes = f.optional_member("episodes_trained")) r.episodes_trained = episodes->as_int();
  if (const auto seconds = f.optional_member("train_seconds")) r.train_seconds = seconds->as_number();
  if (const auto host = f.optional_member("host")) r.host = host->as_string();
  if (const auto rank = f.optional_member("rank")) r.rank = rank->as_int();
  if (const auto lost = f.optional_member("lost")) m.lost = lost->as_int();
  if (const auto visited = f.optional_member("visited"))
    for (Risk k : kAllRisks) m.visited[static_cast<int>(k)] = visited->member(risk_name(k)).as_int();
  if (const auto dynamics = f.optional_member("dynamics")) r.dynamics = read_dynamics(*dynamics);
  if (const auto start = f.optional_member("start_risk"))
    for (Risk k : kAllRisks) {
      const JsonField c = start->member(risk_name(k));
      r.start_risk[static_cast<int>(k)] = {c.member("pois").as_int(), c.member("rescued").as_int(),
                                           c.member("lost").as_int()};
    }
  if (const auto fresh = f.optional_member("fresh_fire")) r.id.fresh_fire = fresh->as_bool();
  if (const auto shield = f.optional_member("shield")) r.id.shield = shield->as_bool();
  if (const auto overrides = f.optional_member("shield_overrides")) r.shield_overrides = overrides->as_int();
  if (const auto unseen = f.optional_member("unseen")) r.unseen = read_unseen(*unseen);
  if (const auto ceiling = f.optional_member("ceiling"))
    r.ceiling = Ceiling{read_unseen(*ceiling), ceiling->member("exact").as_bool()};
  if (const auto best = f.optional_member("best_return"))
    r.best_return = BestReturn{best->member("reward").as_number(), best->member("energy").as_number(),
                               best->member("exact").as_bool()};
  if (const auto front = f.optional_member("front")) {
    r.front = FrontPlace{front->member("on_front").as_bool(), std::nullopt};
    if (const auto ratio = front->optional_member("hypervolume_ratio")) r.front->hypervolume_ratio = ratio->as_number();
  }
  if (const auto fleet = f.optional_member("fleet")) {
    r.fleet = read_fleet(*fleet);
    r.id.fleet = r.fleet->size;
  }
  for (const auto& [key, value] : line.items())
    if (!known_key(key)) r.summary[key] = value;
  if (const auto nested = line.find("summary"); nested != line.end() && nested->is_object())
    for (const auto& [key, value] : nested->items()) r.summary[key] = value;
  return r;
}

int rescued_of(const Metrics& metrics) {
  int rescued = 0;
  for (int v : metrics.visited) rescued += v;
  return rescued;
}

int unseen_count(const ResultRecord& record) {
  if (record.unseen) return record.unseen->count;
  return record.ceiling ? record.ceiling->flights.count : 0;
}

std::optional<bool> exact_of(const ResultRecord& record) {
  const auto it = record.summary.find("exact");
  if (it == record.summary.end() || !it->is_boolean()) return std::nullopt;
  return it->get<bool>();
}

}  // namespace farlab::experiment
