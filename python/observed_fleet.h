#pragma once

#include <span>
#include <vector>

#include "python/flight_log.h"
#include "python/observed_episode.h"
#include "sim/fleet.h"

namespace farlab::python {

// Each UAV's observation of a fleet (SPEC section 10) into `obs`, size() observations one after
// another: UAV u's is the lone UAV's planes of its view (FleetState::view), its own cell and battery
// in the shared PoIs and fire, given `start` (observe).
void observe_fleet(const Field& field, const FleetState& fleet, std::span<const float> start, std::span<float> obs);

// Ended by the fleet itself (every UAV landed or lost), not by a UAV's step cap; truncated when
// a UAV reached the cap.
bool fleet_terminated(const FleetState& fleet);
bool fleet_truncated(const FleetState& fleet);

// A fleet's episode (farlab.Env's on a fleet scenario) with its UAVs' observations kept current in a
// caller's buffer (size() * observation_floats(field)).
class ObservedFleet {
 public:
  explicit ObservedFleet(const Field& field);

  // Starts a new episode and writes its observations into `obs`.
  void reset(const Field& field, std::span<float> obs);
  // Flies one joint step and writes the observations after it. Precondition: !state().done().
  FleetStepResult step(const Field& field, const JointAction& actions, std::span<float> obs);

  const FleetState& state() const { return state_; }
  const FleetLog& log() const { return log_; }
  FleetMetrics metrics() const { return log_.metrics(state_); }

 private:
  FleetState state_;
  FleetLog log_;
  std::vector<float> start_;  // a UAV's first observation, every UAV's at the start
};

}  // namespace farlab::python
