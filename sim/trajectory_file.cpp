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

// Reads a lone UAV's metrics, or a fleet's besides `landed` and `uavs` when `fleet`.
// Returns whether the file gave the detailed metrics (reward parts and rescue steps).
bool read_metrics(const JsonField& f, Metrics& m, bool dynamic, bool fleet = false) {
  std::vector<std::string_view> known = {"coverage", "safety", "energy",       "steps",      "collisions",
                                         "returned", "reward", "reward_parts", "rescue_step"};
  if (dynamic) known.insert(known.end(), {"lost", "visited"});
  if (fleet) known.insert(known.end(), {"landed", "uavs"});
  f.reject_unknown_members(known, "unknown metric");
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

// A fleet's metrics: the fleet's as a lone UAV's, then `landed` and one entry of `uavs` per UAV.
bool read_fleet_metrics(const JsonField& f, FleetMetrics& m, int size, bool dynamic) {
  const bool detailed = read_metrics(f, m.fleet, dynamic, true);
  m.size = size;
  m.landed = read_count(f.member("landed"));
  if (m.landed > size) f.member("landed").fail(fmt::format("is {}, more than the {} UAVs", m.landed, size));
  const JsonField uavs = f.member("uavs");
  if (uavs.array_size() != static_cast<std::size_t>(size))
    uavs.fail(fmt::format("must hold {} entries, one per UAV, not {}", size, uavs.array_size()));
  for (int u = 0; u < size; ++u) {
    const JsonField e = uavs.element(u);
    e.reject_unknown_members({"steps", "collisions", "visited", "energy", "returned", "reward"}, "unknown metric");
    UavMetrics& um = m.uavs[u];
    um.steps = read_count(e.member("steps"));
    um.collisions = read_count(e.member("collisions"));
    um.visited = read_count(e.member("visited"));
    um.energy = e.member("energy").as_number();
    um.returned = e.member("returned").as_bool();
    um.reward = e.member("reward").as_number();
  }
  return detailed;
}

// The embedded scenario, whose features must be those of the file's format.
Scenario read_embedded_scenario(const JsonField& f, std::string_view format) {
  Scenario s = read_scenario_field(f.member("scenario"));
  const std::string_view expected = trajectory_format(s);
  if (format == expected) return s;
  const std::string what = format == kTrajectoryFormatV3     ? "has no fleet"
                           : expected == kTrajectoryFormatV3 ? fmt::format("has a fleet of {} UAVs", s.fleet)
                           : expected == kTrajectoryFormatV2 ? "has dynamics or no-fly cells"
                                                             : "uses no v2 feature";
  f.fail_at("format",
            fmt::format("is {}, but its scenario {} (write {})", json_quoted(format), what, json_quoted(expected)));
}

// Each cell of `cells` inside the scenario's field.
void require_inside(const JsonField& cells, const std::vector<Cell>& read, const Scenario& s) {
  for (std::size_t i = 0; i < read.size(); ++i) {
    const Cell c = read[i];
    if (c.x < 0 || c.y < 0 || c.x >= s.width || c.y >= s.height)
      cells.element(i).fail(fmt::format("cell {} is outside the {}x{} field", to_string(c), s.width, s.height));
  }
}

// `cells` must have one entry more than the `actions` entries: the start.
void require_cell_count(const JsonField& cells, std::size_t action_count) {
  const std::size_t cell_count = cells.array_size();
  if (cell_count != action_count + 1)
    cells.fail(fmt::format("has {} entries, expected {} (one more than the {} actions)", cell_count, action_count + 1,
                           action_count));
}

Trajectory read_lone_trajectory(const JsonField& f, std::string_view format) {
  f.reject_unknown_members({"format", "scenario", "planner", "actions", "cells", "metrics"}, "unknown field");
  Trajectory t;
  t.scenario = read_embedded_scenario(f, format);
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
  require_cell_count(cells, action_count);
  t.cells = cells.as_cells();
  require_inside(cells, t.cells, t.scenario);

  t.detailed_metrics = read_metrics(f.member("metrics"), t.metrics, t.scenario.dynamics.has_value());
  return t;
}

const char* why_done(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::Landed: return "it landed";
    case EpisodeEnd::BatteryExhausted: return "its battery ran out";
    case EpisodeEnd::StepCap: return "the step cap ended the episode";
    case EpisodeEnd::Collision: return "a collision ended its flight";
    case EpisodeEnd::Running: break;
  }
  return "it is flying";
}

// The joint actions, each entry checked against the UAVs still flying when it is taken: the
// letters mean nothing without the replay, so the reader steps the fleet as it goes.
std::vector<JointAction> read_joint_actions(const JsonField& actions, const Scenario& scenario) {
  const Field field(scenario);
  FleetState state(field);
  const std::size_t count = actions.array_size();
  const std::size_t size = static_cast<std::size_t>(state.size());
  std::vector<JointAction> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const JsonField entry = actions.element(i);
    const std::string text = entry.as_string();
    const std::size_t number = i + 1;  // joint steps count from 1, as rescue steps do
    if (text.size() != size)
      entry.fail(fmt::format("joint step {}: {} is not {} letters (one per UAV, \"-\" for a UAV done flying)", number,
                             json_quoted(text), size));
    JointAction joint{};
    for (std::size_t u = 0; u < size; ++u) {
      const std::string_view letter(&text[u], 1);
      const UavState& uav = state.uav(static_cast<int>(u));
      if (letter == "-") {
        if (uav.flying()) entry.fail(fmt::format("joint step {}: UAV {} is still flying, but has \"-\"", number, u));
        continue;
      }
      const auto action = action_from_letter(letter);
      if (!action)
        entry.fail(fmt::format("joint step {}: UAV {}: unknown action {} in {} (expected N, E, S, W, L or -)", number,
                               u, json_quoted(letter), json_quoted(text)));
      if (!uav.flying())
        entry.fail(fmt::format("joint step {}: UAV {} is done flying ({}), but has {} (expected \"-\")", number, u,
                               why_done(uav.end), json_quoted(letter)));
      joint[u] = *action;
    }
    out.push_back(joint);
    if (!state.done()) step(field, state, joint);
  }
  return out;
}

FleetTrajectory read_fleet_trajectory(const JsonField& f) {
  f.reject_unknown_members({"format", "scenario", "planner", "actions", "cells", "metrics"}, "unknown field");
  FleetTrajectory t;
  t.scenario = read_embedded_scenario(f, kTrajectoryFormatV3);
  t.planner = f.member("planner").as_string();
  const JsonField actions = f.member("actions");
  t.actions = read_joint_actions(actions, t.scenario);

  const JsonField cells = f.member("cells");
  require_cell_count(cells, t.actions.size());
  const std::size_t size = static_cast<std::size_t>(t.size());
  for (std::size_t i = 0; i < cells.array_size(); ++i) {
    const JsonField entry = cells.element(i);
    if (entry.array_size() != size)
      entry.fail(fmt::format("must hold {} cells, one per UAV, not {}", size, entry.array_size()));
    t.cells.push_back(entry.as_cells());
    require_inside(entry, t.cells.back(), t.scenario);
  }

  t.detailed_metrics = read_fleet_metrics(f.member("metrics"), t.metrics, t.size(), t.scenario.dynamics.has_value());
  return t;
}

AnyTrajectory read_any_trajectory(const JsonField& f) {
  const std::string_view format = f.require_format({kTrajectoryFormat, kTrajectoryFormatV2, kTrajectoryFormatV3});
  if (format == kTrajectoryFormatV3) return read_fleet_trajectory(f);
  return read_lone_trajectory(f, format);
}

// Writes what every trajectory file holds, then checks by reading it back rather than repeat the
// reader's checks here: what the reader would reject (a cell count off by one, a metric that is
// NaN) must not reach a file.
template <class T>
ordered_json checked_trajectory_json(const T& t, ordered_json actions, ordered_json cells, ordered_json metrics) {
  ordered_json j;
  j["format"] = std::string(trajectory_format(t.scenario));
  j["scenario"] = scenario_to_json(t.scenario);
  j["planner"] = t.planner;
  j["actions"] = std::move(actions);
  j["cells"] = std::move(cells);
  j["metrics"] = std::move(metrics);
  bool same_kind = false;
  try {
    same_kind = std::holds_alternative<T>(any_trajectory_from_json(j, "trajectory"));
  } catch (const FileError& e) {
    throw std::invalid_argument(fmt::format("cannot write trajectory: {}: {}", e.field, e.problem));
  }
  // A fleet of one would read back as a lone UAV's: its file is a Trajectory's.
  if (!same_kind)
    throw std::invalid_argument(fmt::format(
        "cannot write trajectory: a fleet's needs a scenario with 2 or more UAVs, not {}", t.scenario.fleet));
  return j;
}

}  // namespace

std::string_view trajectory_format(const Scenario& s) {
  const std::string_view format = scenario_format(s);
  return format == kScenarioFormat     ? kTrajectoryFormat
         : format == kScenarioFormatV2 ? kTrajectoryFormatV2
                                       : kTrajectoryFormatV3;
}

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

ordered_json metrics_to_json(const FleetMetrics& m, bool detailed, bool dynamic) {
  ordered_json j = metrics_to_json(m.fleet, detailed, dynamic);
  j["landed"] = m.landed;
  ordered_json uavs = ordered_json::array();
  for (int u = 0; u < m.size; ++u) {
    const UavMetrics& um = m.uavs[u];
    uavs.push_back({{"steps", um.steps},
                    {"collisions", um.collisions},
                    {"visited", um.visited},
                    {"energy", um.energy},
                    {"returned", um.returned},
                    {"reward", um.reward}});
  }
  j["uavs"] = std::move(uavs);
  return j;
}

Trajectory trajectory_from_json(const nlohmann::json& json, std::string_view source_name) {
  const JsonField f(json, source_name);
  AnyTrajectory t = read_any_trajectory(f);
  if (const auto* fleet = std::get_if<FleetTrajectory>(&t))
    f.fail_at("format", fmt::format("is {}, a fleet of {} UAVs: only a lone UAV's {} or {} is read here",
                                    json_quoted(kTrajectoryFormatV3), fleet->size(), json_quoted(kTrajectoryFormat),
                                    json_quoted(kTrajectoryFormatV2)));
  return std::get<Trajectory>(std::move(t));
}

Trajectory read_trajectory_file(const std::filesystem::path& path) {
  const std::string source = path.string();
  return trajectory_from_json(parse_json_text(read_file_bytes(path), source), source);
}

AnyTrajectory any_trajectory_from_json(const nlohmann::json& json, std::string_view source_name) {
  return read_any_trajectory(JsonField(json, source_name));
}

AnyTrajectory read_any_trajectory_file(const std::filesystem::path& path) {
  const std::string source = path.string();
  return any_trajectory_from_json(parse_json_text(read_file_bytes(path), source), source);
}

ordered_json trajectory_to_json(const Trajectory& t) {
  ordered_json actions = ordered_json::array();
  for (Action a : t.actions) actions.push_back(std::string(1, action_letter(a)));
  return checked_trajectory_json(t, std::move(actions), cells_to_json(t.cells),
                                 metrics_to_json(t.metrics, t.detailed_metrics, t.scenario.dynamics.has_value()));
}

ordered_json trajectory_to_json(const FleetTrajectory& t) {
  if (auto problem = find_scenario_problem(t.scenario))
    throw std::invalid_argument(fmt::format("cannot write scenario: {}: {}", problem->field, problem->message));
  const Field field(t.scenario);
  FleetState state(field);
  ordered_json actions = ordered_json::array();
  for (const JointAction& joint : t.actions) {
    std::string letters;
    for (int u = 0; u < state.size(); ++u) letters += state.uav(u).flying() ? action_letter(joint[u]) : '-';
    actions.push_back(std::move(letters));
    if (!state.done()) step(field, state, joint);
  }
  ordered_json cells = ordered_json::array();
  for (const std::vector<Cell>& entry : t.cells) cells.push_back(cells_to_json(entry));
  return checked_trajectory_json(t, std::move(actions), std::move(cells),
                                 metrics_to_json(t.metrics, t.detailed_metrics, t.scenario.dynamics.has_value()));
}

void write_trajectory_file(const std::filesystem::path& path, const Trajectory& trajectory) {
  write_file_atomically(path, to_file_text(trajectory_to_json(trajectory)));
}

void write_trajectory_file(const std::filesystem::path& path, const FleetTrajectory& trajectory) {
  write_file_atomically(path, to_file_text(trajectory_to_json(trajectory)));
}

}  // namespace farlab
