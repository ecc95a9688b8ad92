#pragma once

#include "sim/fleet_present.h"

namespace farlab {

// A UAV's action given the others' (SPEC section 10), for fleets whose UAVs each follow a policy
// of their own: a move into a cell another flying UAV holds (not the base) is a collision that
// leaves both where they are, and two UAVs that each want the other's cell would collide for
// ever. The lower-numbered UAV has the right of way. UAV u, wanting the cell of UAV v, waits a
// step when v is yet to move in this step (v > u) or moved there in it (both may well move on),
// and steps aside when v stayed there (it waits, perhaps for u's own cell) or v, yet to move, can
// leave only through u's cell: to the first of N, E, S, W that is free now, or waits if none is.
// It waits by hovering, or on the base, where L lands, by a move off the field, which stays at
// the same cost. Any other action stands.
// `moved` is the fleet with UAVs 0..u-1 moved in this step.
Action give_way(const FleetPresent& present, const FleetState& moved, int u, Action wanted);

}  // namespace farlab
