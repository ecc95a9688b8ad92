#pragma once

#include <span>
#include <vector>

#include "sim/fleet.h"

namespace farlab {

// The joint flight of a fleet from `from` along planned routes: each UAV u still flying flies
// through orders[u] (PoIs by index, where they stand in `from`), home and L. The UAVs are planned
// one after another in `plan_order`, each leg the earliest flight in space and time that never
// meets the UAVs planned before it (SPEC section 10: a move into another flying UAV's cell is a
// collision, the base excepted, and UAVs move in UAV order within a joint step), hovering where it
// must (L off the base), and that crosses no waiting PoI but its own next. `ignition` is the fire
// planned on, the tick at which each cell ignites (empty: the field's blocked cells only). A PoI
// out of reach in time is left out; a way home that must cross a waiting PoI or meet another UAV
// is taken if there is no other. Each UAV's entries after it landed read L.
std::vector<JointAction> fly_routes(const Field& field, const FleetState& from, std::span<const int> ignition,
                                    const std::vector<std::vector<int>>& orders, const std::vector<int>& plan_order);

}  // namespace farlab
