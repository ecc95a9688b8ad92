#include "sim/trajectory.h"

#include <fmt/format.h>
#include <cmath>

namespace farlab {

Trajectory make_trajectory(const Field& field, std::string planner, const EpisodeRecord& episode) {
  Trajectory t{field.scenario(), std::move(planner), episode.actions, episode.cells, episode.metrics, true};
  // What the file holds: a /1 file has no visits per class, so the trajectory read back equals this one.
  if (!field.dynamic()) t.metrics.visited = {};
  return t;
}

namespace {

constexpr double kRealTolerance = 1e-9;

void compare_real(std::vector<std::string>& out, const char* name, double file, double replayed) {
  if (!(std::fabs(file - replayed) <= kRealTolerance))
    out.push_back(fmt::format("metrics.{}: file has {}, replay gives {}", name, file, replayed));
}

void compare_int(std::vector<std::string>& out, const char* name, long file, long replayed) {
  if (file != replayed) out.push_back(fmt::format("metrics.{}: file has {}, replay gives {}", name, file, replayed));
}

std::string optional_text(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : "null"; }

}  // namespace

std::vector<std::string> trajectory_disagreements(const Trajectory& t, const EpisodeRecord& r) {
  std::vector<std::string> out;
  if (r.steps_taken() < t.actions.size())
    out.push_back(
        fmt::format("actions[{}]: the episode already ended after step {}", r.steps_taken(), r.steps_taken()));
  if (t.cells.size() != r.cells.size())
    out.push_back(fmt::format("cells: file has {} entries, replay gives {}", t.cells.size(), r.cells.size()));
  for (std::size_t i = 0; i < std::min(t.cells.size(), r.cells.size()); ++i)
    if (t.cells[i] != r.cells[i]) {
      out.push_back(
          fmt::format("cells[{}]: file has {}, replay gives {}", i, to_string(t.cells[i]), to_string(r.cells[i])));
      break;
    }
  const Metrics& f = t.metrics;
  const Metrics& m = r.metrics;
  compare_real(out, "coverage", f.coverage, m.coverage);
  compare_real(out, "safety", f.safety, m.safety);
  compare_real(out, "energy", f.energy, m.energy);
  compare_int(out, "steps", f.steps, m.steps);
  compare_int(out, "collisions", f.collisions, m.collisions);
  if (f.returned != m.returned)
    out.push_back(fmt::format("metrics.returned: file has {}, replay gives {}", f.returned, m.returned));
  compare_real(out, "reward", f.reward, m.reward);
  const bool dynamic = t.scenario.dynamics.has_value();
  if (dynamic) compare_int(out, "lost", f.lost, m.lost);
  if (t.detailed_metrics && dynamic)
    for (Risk k : kAllRisks)
      compare_int(out, fmt::format("visited.{}", risk_name(k)).c_str(), f.visited[static_cast<int>(k)],
                  m.visited[static_cast<int>(k)]);
  if (t.detailed_metrics) {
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
  return out;
}

}  // namespace farlab
