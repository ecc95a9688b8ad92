#pragma once

#include <span>
#include <string>
#include <vector>

#include "sim/episode_record.h"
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

// The trajectory file of an episode a planner flew on a field.
Trajectory make_trajectory(const Field& field, std::string planner, const EpisodeRecord& episode);

// Where a trajectory's cells and metrics disagree with replaying its actions, one line each
// (metric reals within 1e-9); empty when it checks out.
std::vector<std::string> trajectory_disagreements(const Trajectory& trajectory, const EpisodeRecord& replayed);

}  // namespace farlab
