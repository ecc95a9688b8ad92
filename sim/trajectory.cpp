#include "sim/trajectory.h"

#include <fmt/format.h>
#include <cmath>

namespace farlab {

Replay replay(const Field& field, std::span<const Action> actions) {
  Replay out;
  EpisodeState state = start_episode(field);
  MetricsTracker tracker(field);
  out.rescue_step.assign(field.poi_count(), -1);
  out.cells.push_back(field.cell(state.cell));
  for (Action a : actions) {
    if (state.done()) break;
    const StepResult r = step(field, state, a);
    tracker.record(state, r);
    if (r.event == StepEvent::Visit) out.rescue_step[r.poi] = state.steps;
    out.results.push_back(r);
    out.cells.push_back(field.cell(state.cell));
  }
  out.final_state = state;
  out.metrics = tracker.metrics(state);
  return out;
}

Trajectory make_trajectory(const Field& field, std::string planner, std::span<const Action> actions) {
  Replay r = replay(field, actions);
  return Trajectory{field.scenario(),
                    std::move(planner),
                    {actions.begin(), actions.begin() + static_cast<std::ptrdiff_t>(r.steps_taken())},
                    std::move(r.cells),
                    r.metrics,
                    true};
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

std::vector<std::string> trajectory_disagreements(const Trajectory& t, const Replay& r) {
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
