#pragma once

#include <array>

#include "sim/fleet.h"
#include "sim/metrics.h"

namespace farlab {

// One UAV's part of a fleet's metrics (SPEC section 10, `uavs`).
struct UavMetrics {
  int steps = 0;
  int collisions = 0;
  int visited = 0;
  double energy = 1;  // max(0, En_T) / CE of its own battery
  bool returned = false;
  double reward = 0;
  friend bool operator==(const UavMetrics&, const UavMetrics&) = default;
};

// The metrics of a fleet's episode (SPEC section 10). `fleet` reads as a lone UAV's: coverage by
// any UAV, safety over all UAV steps, energy the mean of the UAVs', steps the makespan in joint
// steps, returned when every UAV landed, the reward the sum, rescue steps in joint steps. With
// K = 1 it equals the lone UAV's Metrics.
struct FleetMetrics {
  Metrics fleet;
  int landed = 0;
  int size = 0;
  std::array<UavMetrics, kMaxFleet> uavs{};
  friend bool operator==(const FleetMetrics&, const FleetMetrics&) = default;
};

// Adds up a fleet's joint steps into its metrics.
class FleetMetricsTracker {
 public:
  explicit FleetMetricsTracker(const Field& field) : field_(&field) {}

  // Records a joint step, given the state after it.
  void record(const FleetState& after, const FleetStepResult& result);
  FleetMetrics metrics(const FleetState& state) const;

 private:
  const Field* field_;
  double reward_ = 0;
  RewardParts parts_;
  std::array<long, kRiskCount> rescue_step_sum_{};
  std::array<int, kRiskCount> rescue_count_{};
};

}  // namespace farlab
