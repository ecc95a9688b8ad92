#pragma once

#include <span>
#include <string>
#include <vector>

#include "sim/episode_record.h"
#include "sim/fleet_record.h"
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

// A fleet's episode as a farlab-trajectory/3 file holds it (SPEC section 10).
//
// A type beside Trajectory, as FleetRecord stands beside EpisodeRecord, rather than one type
// with K: Trajectory is what every reader of /1 and /2 files takes (the window, Python, the
// experiment, replay() on its actions), and K = 1 must stay that to the byte; a fleet's joint
// actions, K cells per step and per-UAV metrics are other values. What the two share is written
// once: the embedded scenario, the metrics object (the fleet's Metrics goes through the lone
// UAV's reader and writer, `landed` and `uavs` added) and the comparisons of replayed metrics.
struct FleetTrajectory {
  Scenario scenario;  // scenario.fleet UAVs, 2..8
  std::string planner;
  // One per joint step. The entry of a UAV done flying (the file's "-"), and those past K, is
  // Action{}: which UAVs fly is the replay's to say, not the actions'.
  std::vector<JointAction> actions;
  std::vector<std::vector<Cell>> cells;  // the start, then after every joint step; K cells each
  FleetMetrics metrics;
  bool detailed_metrics = true;  // as Trajectory's, for the fleet's Metrics

  int size() const { return scenario.fleet; }
  friend bool operator==(const FleetTrajectory&, const FleetTrajectory&) = default;
};

// The metrics of a whole flight, what a summary line prints: the lone UAV's, or the fleet's.
inline const Metrics& flight_metrics(const Metrics& metrics) { return metrics; }
inline const Metrics& flight_metrics(const FleetMetrics& metrics) { return metrics.fleet; }

// The trajectory file of an episode a planner flew on a field.
Trajectory make_trajectory(const Field& field, std::string planner, const EpisodeRecord& episode);
// The trajectory file of a fleet's episode (field.fleet_size() > 1).
FleetTrajectory make_trajectory(const Field& field, std::string planner, const FleetRecord& episode);

// The episode a trajectory's actions fly on `field`: its own scenario's, or another realisation
// of its fire.
EpisodeRecord replay_trajectory(const Field& field, const Trajectory& trajectory);
FleetRecord replay_trajectory(const Field& field, const FleetTrajectory& trajectory);

// The cells of a fleet's state, one per UAV in UAV order.
std::vector<Cell> fleet_cells(const Field& field, const FleetState& state);

// Where a trajectory's cells and metrics disagree with replaying its actions, one line each
// (metric reals within 1e-9); empty when it checks out.
std::vector<std::string> trajectory_disagreements(const Trajectory& trajectory, const EpisodeRecord& replayed);
std::vector<std::string> trajectory_disagreements(const FleetTrajectory& trajectory, const FleetRecord& replayed);

}  // namespace farlab
