#pragma once

#include <vector>

#include "planners/flight_paths.h"

namespace farlab {

// The flight through PoIs (by index) in order from the base: a shortest path leg by leg,
// steering clear of PoIs the route does not take, then L on the base.
std::vector<Action> route_actions(const Field& field, const FlightPaths& paths, const std::vector<int>& poi_order);

}  // namespace farlab
