#include "sim/trajectory.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>

namespace farlab {

Trajectory make_trajectory(const Field& field, std::string planner, const EpisodeRecord& episode) {
  Trajectory t{field.scenario(), std::move(planner), episode.actions, episode.cells, episode.metrics, true};
  // What the file holds: a /1 file has no visits per class, so the trajectory read back equals this one.
  if (!field.dynamic()) t.metrics.visited = {};
  return t;
}

EpisodeRecord replay_trajectory(const Field& field, const Trajectory& t) { return replay(field, t.actions); }
FleetRecord replay_trajectory(const Field& field, const FleetTrajectory& t) { return replay_fleet(field, t.actions); }

std::vector<Cell> fleet_cells(const Field& field, const FleetState& state) {
  std::vector<Cell> cells;
  for (int u = 0; u < state.size(); ++u) cells.push_back(field.cell(state.uav(u).cell));
  return cells;
}

FleetTrajectory make_trajectory(const Field& field, std::string planner, const FleetRecord& episode) {
  FleetTrajectory t{field.scenario(), std::move(planner), {}, {}, episode.metrics, true};
  // As the file holds them (its "-" reads as Action{}), so that the trajectory read back equals this one.
  for (int k = 0; k < episode.steps(); ++k) {
    JointAction joint{};
    for (int u = 0; u < episode.size(); ++u)
      if (episode.flew(k, u)) joint[u] = episode.actions[k][u];
    t.actions.push_back(joint);
  }
  for (const FleetState& state : episode.states) t.cells.push_back(fleet_cells(field, state));
  if (!field.dynamic()) t.metrics.fleet.visited = {};
  return t;
}

namespace {

constexpr double kRealTolerance = 1e-9;

void compare_real(std::vector<std::string>& out, std::string_view name, double file, double replayed) {
  if (!(std::fabs(file - replayed) <= kRealTolerance))
    out.push_back(fmt::format("metrics.{}: file has {}, replay gives {}", name, file, replayed));
}

// Counts and flags, which must be equal.
template <class T>
void compare_exact(std::vector<std::string>& out, std::string_view name, T file, T replayed) {
  if (file != replayed) out.push_back(fmt::format("metrics.{}: file has {}, replay gives {}", name, file, replayed));
}

std::string optional_text(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : "null"; }

// The metrics a lone UAV's file and a fleet's (its `fleet` part) both hold.
void compare_metrics(std::vector<std::string>& out, const Metrics& f, const Metrics& m, bool dynamic, bool detailed) {
  compare_real(out, "coverage", f.coverage, m.coverage);
  compare_real(out, "safety", f.safety, m.safety);
  compare_real(out, "energy", f.energy, m.energy);
  compare_exact(out, "steps", f.steps, m.steps);
  compare_exact(out, "collisions", f.collisions, m.collisions);
  compare_exact(out, "returned", f.returned, m.returned);
  compare_real(out, "reward", f.reward, m.reward);
  if (dynamic) compare_exact(out, "lost", f.lost, m.lost);
  if (detailed && dynamic)
    for (Risk k : kAllRisks)
      compare_exact(out, fmt::format("visited.{}", risk_name(k)), f.visited[static_cast<int>(k)],
                    m.visited[static_cast<int>(k)]);
  if (detailed) {
    compare_real(out, "reward_parts.end", f.reward_parts.end, m.reward_parts.end);
    compare_real(out, "reward_parts.poi", f.reward_parts.poi, m.reward_parts.poi);
    compare_real(out, "reward_parts.col", f.reward_parts.col, m.reward_parts.col);
    compare_real(out, "reward_parts.pow", f.reward_parts.pow, m.reward_parts.pow);
    for (Risk k : kAllRisks) {
      const auto& a = f.rescue_step[static_cast<int>(k)];
      const auto& b = m.rescue_step[static_cast<int>(k)];
      if (a.has_value() != b.has_value() || (a && !(std::fabs(*a - *b) <= kRealTolerance)))
        out.push_back(fmt::format("metrics.rescue_step.{}: file has {}, replay gives {}", risk_name(k),
                                  optional_text(a), optional_text(b)));
    }
  }
}

void compare_step_count(std::vector<std::string>& out, std::size_t actions, std::size_t steps, const char* step) {
  if (steps < actions)
    out.push_back(fmt::format("actions[{}]: the episode already ended after {} {}", steps, step, steps));
}

// The first UAV whose cell in entry i of a fleet's cells is not the replay's.
std::optional<std::string> cell_disagreement(const Field& field, std::size_t i, const std::vector<Cell>& file,
                                             const FleetState& replayed) {
  const std::vector<Cell> cells = fleet_cells(field, replayed);
  for (std::size_t u = 0; u < std::min(file.size(), cells.size()); ++u)
    if (file[u] != cells[u])
      return fmt::format("cells[{}][{}]: file has {}, replay gives {} (UAV {} after joint step {})", i, u,
                         to_string(file[u]), to_string(cells[u]), u, i);
  return std::nullopt;
}

}  // namespace

std::vector<std::string> trajectory_disagreements(const Trajectory& t, const EpisodeRecord& r) {
  std::vector<std::string> out;
  compare_step_count(out, t.actions.size(), r.steps_taken(), "step");
  if (t.cells.size() != r.cells.size())
    out.push_back(fmt::format("cells: file has {} entries, replay gives {}", t.cells.size(), r.cells.size()));
  for (std::size_t i = 0; i < std::min(t.cells.size(), r.cells.size()); ++i)
    if (t.cells[i] != r.cells[i]) {
      out.push_back(
          fmt::format("cells[{}]: file has {}, replay gives {}", i, to_string(t.cells[i]), to_string(r.cells[i])));
      break;
    }
  compare_metrics(out, t.metrics, r.metrics, t.scenario.dynamics.has_value(), t.detailed_metrics);
  return out;
}

std::vector<std::string> trajectory_disagreements(const FleetTrajectory& t, const FleetRecord& r) {
  std::vector<std::string> out;
  const Field field(t.scenario);
  compare_step_count(out, t.actions.size(), r.results.size(), "joint step");
  if (t.cells.size() != r.states.size())
    out.push_back(fmt::format("cells: file has {} entries, replay gives {}", t.cells.size(), r.states.size()));
  for (std::size_t i = 0; i < std::min(t.cells.size(), r.states.size()); ++i)
    if (const auto line = cell_disagreement(field, i, t.cells[i], r.states[i])) {
      out.push_back(*line);
      break;
    }
  const FleetMetrics& f = t.metrics;
  const FleetMetrics& m = r.metrics;
  compare_metrics(out, f.fleet, m.fleet, t.scenario.dynamics.has_value(), t.detailed_metrics);
  compare_exact(out, "landed", f.landed, m.landed);
  for (int u = 0; u < t.size(); ++u) {
    const UavMetrics& a = f.uavs[u];
    const UavMetrics& b = m.uavs[u];
    const auto name = [u](const char* metric) { return fmt::format("uavs[{}].{}", u, metric); };
    compare_exact(out, name("steps"), a.steps, b.steps);
    compare_exact(out, name("collisions"), a.collisions, b.collisions);
    compare_exact(out, name("visited"), a.visited, b.visited);
    compare_real(out, name("energy"), a.energy, b.energy);
    compare_exact(out, name("returned"), a.returned, b.returned);
    compare_real(out, name("reward"), a.reward, b.reward);
  }
  return out;
}

}  // namespace farlab
