#pragma once

#include <span>

#include "sim/fleet_record.h"

namespace farlab {

// A fleet's flight by the oracle's order on fleets (SPEC section 10): the most PoIs visited by
// flights in which every UAV lands, then the fewest joint steps until the last landing, then the
// fewest UAV steps in all. The oracle's flights never collide, so a flight with a collision ranks
// with those that do not all land.
struct FleetValue {
  bool landed = false;  // every UAV landed, and none collided
  int visited = 0;
  int makespan = 0;
  int uav_steps = 0;

  bool better_than(const FleetValue& other) const {
    if (landed != other.landed) return landed;
    if (visited != other.visited) return visited > other.visited;
    if (makespan != other.makespan) return makespan < other.makespan;
    return uav_steps < other.uav_steps;
  }
  friend bool operator==(const FleetValue&, const FleetValue&) = default;
};

// The value of flying `actions` on from `from` (until no UAV flies, or the actions run out).
inline FleetValue fleet_value_from(const Field& field, FleetState from, std::span<const JointAction> actions) {
  int collisions = 0;
  for (const JointAction& j : actions) {
    if (from.done()) break;
    const FleetStepResult r = step(field, from, j);
    for (int u = 0; u < from.size(); ++u) collisions += r.took_step(u) && r.uavs[u].event == StepEvent::Collision;
  }
  FleetValue v{from.done() && collisions == 0, from.shared().visited.size(), from.steps(), 0};
  for (int u = 0; u < from.size(); ++u) {
    v.landed = v.landed && from.uav(u).end == EpisodeEnd::Landed;
    v.uav_steps += from.uav(u).steps;
  }
  return v;
}

// The value of a recorded fleet flight.
inline FleetValue fleet_value(const FleetRecord& flown) {
  const FleetMetrics& m = flown.metrics;
  FleetValue v{m.fleet.returned && m.fleet.collisions == 0, flown.final_state().shared().visited.size(), m.fleet.steps,
               0};
  for (int u = 0; u < m.size; ++u) v.uav_steps += m.uavs[u].steps;
  return v;
}

}  // namespace farlab
