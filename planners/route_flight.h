#pragma once

#include <vector>

#include "planners/flight_paths.h"

namespace farlab {

// The flight through PoIs (by index) in order from the base: a shortest path leg by leg,
// steering clear of the other PoIs where it can, then L on the base.
std::vector<Action> route_actions(const Field& field, const FlightPaths& paths, const std::vector<int>& poi_order);

// Whether a flight of `length` moves that visits `visits` PoIs still lands: the battery must
// not run out before the landing step, which may use the last of it (SPEC section 2).
bool route_lands(const Params& params, int length, int visits);

}  // namespace farlab
