#pragma once

#include <array>
#include <cstdint>

#include "sim/episode.h"

namespace farlab {

// One UAV of a fleet (SPEC section 10): what it alone has.
struct UavState {
  int cell = 0;  // Field::index
  int steps = 0;
  int collisions = 0;
  int visited_count = 0;  // PoIs this UAV visited: its r_end is twice this
  double battery = 0;     // En_T of Eq. 6, its own
  double reward = 0;      // its rewards so far
  EpisodeEnd end = EpisodeEnd::Running;

  bool flying() const { return end == EpisodeEnd::Running; }
  friend bool operator==(const UavState&, const UavState&) = default;
};

// One action per UAV, in UAV order; the entries of UAVs done flying, and those past the
// fleet's size, are not read.
using JointAction = std::array<Action, kMaxFleet>;

// The state of a fleet's episode: K UAVs and what they share, the PoIs visited and lost, the
// fire's tick, where fleeing PoIs stand and N_LR. A flat value like EpisodeState; with K = 1
// it steps exactly as EpisodeState does.
class FleetState {
 public:
  FleetState() = default;
  // K UAVs on the base with full batteries (K = field.fleet_size() unless given).
  explicit FleetState(const Field& field) : FleetState(field, field.fleet_size()) {}
  FleetState(const Field& field, int size);

  int size() const { return size_; }
  const UavState& uav(int u) const { return uavs_[u]; }
  // Joint steps so far: the makespan once done.
  int steps() const { return steps_; }
  // The PoIs visited by any UAV, the fire's tick, the PoIs lost and where they stand, N_LR.
  // Its own UAV fields are not the fleet's: read uav(u).
  const EpisodeState& shared() const { return shared_; }
  int flying() const;
  bool done() const { return flying() == 0; }
  // Whether a UAV still flying other than `except` stands on `cell`.
  bool uav_at(int cell, int except = -1) const;

  // The episode as UAV u sees it: its own cell, battery, steps and visits in the shared state.
  // A lone-UAV planner acts on it; with K = 1 it is the fleet's state as EpisodeState.
  EpisodeState view(int u) const;

  friend bool operator==(const FleetState&, const FleetState&) = default;

 private:
  friend struct FleetStep;
  std::array<UavState, kMaxFleet> uavs_{};
  int size_ = 0;
  int steps_ = 0;
  EpisodeState shared_;
};

// What one joint step did, per UAV; only the UAVs that flew into it took a step.
struct FleetStepResult {
  std::array<StepResult, kMaxFleet> uavs{};
  std::uint8_t flew = 0;  // bit u: UAV u took a step

  bool took_step(int u) const { return (flew >> u) & 1u; }
  double reward() const;
  friend bool operator==(const FleetStepResult&, const FleetStepResult&) = default;
};

// UAV u's action resolved on `state` as a joint step resolves it, before any tick: on the fire
// and the PoIs of now and the cells of the other UAVs as they stand. A planner may compute this
// (FleetPresent::resolve) for the UAVs before u in a step. Precondition: state.uav(u).flying().
StepResult resolve_uav(const Field& world, FleetState& state, int u, Action action);

// One joint step (SPEC section 10): each UAV still flying takes its action in UAV order on the
// field as the UAVs before it left it, another flying UAV's cell (not the base) blocking like
// fire; then the fire's tick if one is due and a UAV still flies. Precondition: !state.done().
FleetStepResult step(const Field& field, FleetState& state, const JointAction& actions);

}  // namespace farlab
