#include "experiment/result_record.h"

#include <fmt/format.h>

#include <array>

#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/trajectory_file.h"

namespace farlab::experiment {

namespace {

using nlohmann::ordered_json;

constexpr std::array<std::string_view, 24> kKnownKeys = {
    "format",     "program",        "preset", "configuration", "scenario_file", "scenario",         "seed",
    "planner",    "planner_preset", "budget", "coverage",      "safety",        "energy",           "steps",
    "collisions", "returned",       "reward", "reward_parts",  "rescue_step",   "episodes_trained", "train_seconds",
    "host",       "rank",           "summary"};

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

}  // namespace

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
  const ordered_json metrics = metrics_to_json(r.metrics, true);
  for (const auto& [key, value] : metrics.items()) j[key] = value;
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
  for (const auto& [key, value] : line.items())
    if (!known_key(key)) r.summary[key] = value;
  if (const auto nested = line.find("summary"); nested != line.end() && nested->is_object())
    for (const auto& [key, value] : nested->items()) r.summary[key] = value;
  return r;
}

std::optional<bool> exact_of(const ResultRecord& record) {
  const auto it = record.summary.find("exact");
  if (it == record.summary.end() || !it->is_boolean()) return std::nullopt;
  return it->get<bool>();
}

}  // namespace farlab::experiment
