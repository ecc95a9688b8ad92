#include "sim/trajectory_file.h"

#include <fmt/format.h>

#include <stdexcept>

#include "sim/atomic_write.h"
#include "sim/file_error.h"
#include "sim/json_writer.h"
#include "sim/scenario_file.h"

namespace farlab {

namespace {

using nlohmann::ordered_json;

RewardParts read_reward_parts(const JsonField& f) {
  f.reject_unknown_members({"end", "poi", "col", "pow"}, "unknown reward part");
  return {f.member("end").as_number(), f.member("poi").as_number(), f.member("col").as_number(),
          f.member("pow").as_number()};
}

int read_count(const JsonField& f) {
  const int n = f.as_int();
  if (n < 0) f.fail("must not be negative");
  return n;
}

// Returns whether the file gave the detailed metrics (reward parts and rescue steps).
bool read_metrics(const JsonField& f, Metrics& m, bool dynamic) {
  if (dynamic)
    f.reject_unknown_members({"coverage", "safety", "energy", "steps", "collisions", "returned", "reward", "lost",
                              "reward_parts", "rescue_step", "visited"},
                             "unknown metric");
  else
    f.reject_unknown_members(
        {"coverage", "safety", "energy", "steps", "collisions", "returned", "reward", "reward_parts", "rescue_step"},
        "unknown metric");
  m.coverage = f.member("coverage").as_number();
  m.safety = f.member("safety").as_number();
  m.energy = f.member("energy").as_number();
  m.steps = read_count(f.member("steps"));
  m.collisions = read_count(f.member("collisions"));
  m.returned = f.member("returned").as_bool();
  m.reward = f.member("reward").as_number();
  if (dynamic) m.lost = read_count(f.member("lost"));
  const auto parts = f.optional_member("reward_parts");
  const auto rescue = f.optional_member("rescue_step");
  const auto visited = dynamic ? f.optional_member("visited") : std::nullopt;
  // One without the other would leave half the detail at made-up defaults.
  if (parts.has_value() != rescue.has_value())
    f.fail_at(parts ? "rescue_step" : "reward_parts", "is missing (reward_parts and rescue_step come together)");
  if (dynamic && parts.has_value() != visited.has_value())
    f.fail_at(parts ? "visited" : "reward_parts", "is missing (reward_parts, rescue_step and visited come together)");
  if (!parts) return false;
  if (visited) {
    visited->reject_unknown_members({"HR", "MR", "LR"}, "unknown risk class");
    for (Risk k : kAllRisks) m.visited[static_cast<int>(k)] = read_count(visited->member(risk_name(k)));
  }
  m.reward_parts = read_reward_parts(*parts);
  rescue->reject_unknown_members({"HR", "MR", "LR"}, "unknown risk class");
  for (Risk k : kAllRisks) m.rescue_step[static_cast<int>(k)] = rescue->member(risk_name(k)).as_optional_number();
  return true;
}

Trajectory read_trajectory(const JsonField& f) {
  const bool v2 = f.require_format({kTrajectoryFormat, kTrajectoryFormatV2}) == kTrajectoryFormatV2;
  f.reject_unknown_members({"format", "scenario", "planner", "actions", "cells", "metrics"}, "unknown field");
  Trajectory t;
  t.scenario = read_scenario_field(f.member("scenario"));
  if (v2 != (scenario_format(t.scenario) == kScenarioFormatV2))
    f.fail_at("format", v2 ? fmt::format("is {}, but its scenario uses no v2 feature (write {})",
                                         json_quoted(kTrajectoryFormatV2), json_quoted(kTrajectoryFormat))
                           : fmt::format("is {}, but its scenario has dynamics or no-fly cells (write {})",
                                         json_quoted(kTrajectoryFormat), json_quoted(kTrajectoryFormatV2)));
  const bool dynamic = t.scenario.dynamics.has_value();
  t.planner = f.member("planner").as_string();

  const JsonField actions = f.member("actions");
  const std::size_t action_count = actions.array_size();
  t.actions.reserve(action_count);
  for (std::size_t i = 0; i < action_count; ++i) {
    const JsonField entry = actions.element(i);
    const std::string letter = entry.as_string();
    const auto action = action_from_letter(letter);
    if (!action) entry.fail(fmt::format("unknown action {} (expected N, E, S, W or L)", json_quoted(letter)));
    t.actions.push_back(*action);
  }

  const JsonField cells = f.member("cells");
  const std::size_t cell_count = cells.array_size();
  if (cell_count != action_count + 1)
    cells.fail(fmt::format("has {} entries, expected {} (one more than the {} actions)", cell_count, action_count + 1,
                           action_count));
  t.cells = cells.as_cells();
  const Scenario& s = t.scenario;
  for (std::size_t i = 0; i < t.cells.size(); ++i) {
    const Cell c = t.cells[i];
    if (c.x < 0 || c.y < 0 || c.x >= s.width || c.y >= s.height)
      cells.element(i).fail(fmt::format("cell {} is outside the {}x{} field", to_string(c), s.width, s.height));
  }

  t.detailed_metrics = read_metrics(f.member("metrics"), t.metrics, dynamic);
  return t;
}

}  // namespace

ordered_json metrics_to_json(const Metrics& m, bool detailed, bool dynamic) {
  ordered_json j;
  j["coverage"] = m.coverage;
  j["safety"] = m.safety;
  j["energy"] = m.energy;
  j["steps"] = m.steps;
  j["collisions"] = m.collisions;
  j["returned"] = m.returned;
  j["reward"] = m.reward;
  if (dynamic) j["lost"] = m.lost;
  if (!detailed) return j;
  j["reward_parts"] = {{"end", m.reward_parts.end},
                       {"poi", m.reward_parts.poi},
                       {"col", m.reward_parts.col},
                       {"pow", m.reward_parts.pow}};
  ordered_json rescue = ordered_json::object();
  for (Risk k : kAllRisks) {
    const auto& step = m.rescue_step[static_cast<int>(k)];
    rescue[std::string(risk_name(k))] = step ? ordered_json(*step) : ordered_json(nullptr);
  }
  j["rescue_step"] = std::move(rescue);
  if (dynamic) {
    ordered_json visited = ordered_json::object();
    for (Risk k : kAllRisks) visited[std::string(risk_name(k))] = m.visited[static_cast<int>(k)];
    j["visited"] = std::move(visited);
  }
  return j;
}

Trajectory trajectory_from_json(const nlohmann::json& json, std::string_view source_name) {
  return read_trajectory(JsonField(json, source_name));
}

Trajectory read_trajectory_file(const std::filesystem::path& path) {
  const std::string source = path.string();
  return trajectory_from_json(parse_json_text(read_file_bytes(path), source), source);
}

ordered_json trajectory_to_json(const Trajectory& t) {
  ordered_json j;
  const bool dynamic = t.scenario.dynamics.has_value();
  j["format"] = std::string(scenario_format(t.scenario) == kScenarioFormat ? kTrajectoryFormat : kTrajectoryFormatV2);
  j["scenario"] = scenario_to_json(t.scenario);
  j["planner"] = t.planner;
  ordered_json actions = ordered_json::array();
  for (Action a : t.actions) actions.push_back(std::string(1, action_letter(a)));
  j["actions"] = std::move(actions);
  j["cells"] = cells_to_json(t.cells);
  j["metrics"] = metrics_to_json(t.metrics, t.detailed_metrics, dynamic);
  // Read it back rather than repeat the reader's checks here: what the reader would reject
  // (a cell count off by one, a metric that is NaN) must not reach a file.
  try {
    trajectory_from_json(j, "trajectory");
  } catch (const FileError& e) {
    throw std::invalid_argument(fmt::format("cannot write trajectory: {}: {}", e.field, e.problem));
  }
  return j;
}

void write_trajectory_file(const std::filesystem::path& path, const Trajectory& trajectory) {
  write_file_atomically(path, to_file_text(trajectory_to_json(trajectory)));
}

}  // namespace farlab
