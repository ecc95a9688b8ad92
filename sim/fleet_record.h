#pragma once

#include <functional>
#include <span>
#include <vector>

#include "sim/fleet_metrics.h"

namespace farlab {

// A fleet's episode as a value, recorded once like EpisodeRecord: the state, the step result
// and the metrics after every joint step. The player, the renderer, the trajectory writer and
// evaluate take it; with K = 1 it holds what the lone UAV's EpisodeRecord holds.
struct FleetRecord {
  std::vector<JointAction> actions;        // flown, one per joint step (a done UAV's entry unread)
  std::vector<FleetState> states;          // the start, then after every joint step: steps() + 1
  std::vector<FleetStepResult> results;    // one per joint step
  std::vector<FleetMetrics> metrics_after;  // the metrics of the first k joint steps, k = 0..steps()
  std::vector<int> rescue_step;            // per PoI: the joint step it was visited at, or -1
  std::vector<int> rescuer;                // per PoI: the UAV that visited it, or -1
  // The joint steps (from 1, in order) in which a planner's way-home shield chose a UAV's action
  // over its policy's (SPEC section 11); empty for a replay.
  std::vector<int> shielded;
  FleetMetrics metrics;                    // metrics_after.back()

  int size() const { return states.empty() ? 0 : states.front().size(); }
  int steps() const { return static_cast<int>(results.size()); }
  const FleetState& final_state() const { return states.back(); }
  // Whether UAV u took an action in joint step k (from 0): it was flying before it.
  bool flew(int k, int u) const { return states[k].uav(u).flying(); }
  friend bool operator==(const FleetRecord&, const FleetRecord&) = default;
};

// Records a fleet's episode joint step by joint step from the start.
class FleetRecorder {
 public:
  explicit FleetRecorder(const Field& field);
  const FleetState& state() const { return state_; }
  bool done() const { return state_.done(); }
  // Takes one joint step and records it. Precondition: !done().
  const FleetStepResult& record(const JointAction& actions);
  // The record so far; the recorder is left empty.
  FleetRecord finish();

 private:
  const Field* field_;
  FleetState state_;
  FleetMetricsTracker tracker_;
  FleetRecord record_;
};

// Replays joint actions from the start, stopping where the episode ends.
FleetRecord replay_fleet(const Field& field, std::span<const JointAction> actions);
// Flies the joint actions `act` chooses from the start until no UAV flies.
FleetRecord fly_fleet(const Field& field, const std::function<JointAction(const FleetState&)>& act);

}  // namespace farlab
