#pragma once

#include <span>
#include <string>
#include <vector>

#include "sim/metrics.h"
#include "sim/scenario.h"

namespace farlab {

// One episode as a trajectory file holds it (SPEC section 5): the scenario it ran on,
// the actions, the cells visited (one more than actions: the start) and the metrics.
struct Trajectory {
  Scenario scenario;
  std::string planner;
  std::vector<Action> actions;
  std::vector<Cell> cells;
  Metrics metrics;
  // False when a file gave only SPEC's seven core metrics and not the reward parts and
  // rescue steps: those are then not written back, and trajectory_disagreements skips them.
  bool detailed_metrics = true;

  friend bool operator==(const Trajectory&, const Trajectory&) = default;
};

// An episode replayed action by action on a field.
struct Replay {
  std::vector<Cell> cells;          // the start, then one per step taken
  std::vector<StepResult> results;  // one per step taken
  std::vector<int> rescue_step;     // per PoI: the step it was visited at, or -1
  EpisodeState final_state;
  Metrics metrics;
  // Steps taken; fewer than the actions given when the episode ended early.
  std::size_t steps_taken() const { return results.size(); }
};

// Replays actions from the start of an episode, stopping where the episode ends.
Replay replay(const Field& field, std::span<const Action> actions);

// The trajectory a planner's actions give on a scenario.
Trajectory make_trajectory(const Field& field, std::string planner, std::span<const Action> actions);

// Where a trajectory's cells and metrics disagree with replaying its actions, one line each
// (metric reals within 1e-9); empty when it checks out.
std::vector<std::string> trajectory_disagreements(const Trajectory& trajectory, const Replay& replayed);

}  // namespace farlab
