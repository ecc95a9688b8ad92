#pragma once

#include <functional>
#include <vector>

#include "planners/oracle/fleet_partition.h"
#include "planners/oracle/fleet_value.h"

namespace farlab {

// One UAV's part of a fleet's plan: its PoIs (by index) in visiting order, and its joint steps to
// the landing (kNoFlight: it cannot get home).
struct UavRoute {
  std::vector<int> order;
  int steps = kNoFlight;
};

// The best route of UAV `uav` (an index among the planned UAVs) through some of `pois`, none other.
using UavRouter = std::function<UavRoute(int uav, const std::vector<int>& pois)>;

// The value of routes flown as planned, without one UAV in another's way.
FleetValue planned_value(const std::vector<UavRoute>& routes);

// A split of the PoIs among `uavs` UAVs without a guarantee: `sweep` (the PoIs in order of their
// bearing from the base) cut into `uavs` runs, every starting point tried, then from the best
// starts moves of one PoI to another UAV and swaps of two until none is better by planned_value,
// each UAV's route planned again by `route`; `improved` starts are improved (0: the best start
// as it is, and only the first start is tried).
std::vector<UavRoute> assign_pois(int uavs, const std::vector<int>& sweep, const UavRouter& route, int improved = 3);

}  // namespace farlab
