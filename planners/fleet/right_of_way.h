#pragma once

#include "sim/fleet_present.h"

namespace farlab {

// A UAV's action given the others' (SPEC section 10), for fleets whose UAVs each follow a policy
// of their own: a move into a cell another flying UAV holds (not the base) is a collision that
// leaves both where they are, and two UAVs that each want the other's cell would collide for
// ever. The lower-numbered UAV has the right of way: UAV u, wanting the cell of UAV v, hovers
// when v is yet to move in this step (v > u, and may well move on), and steps aside when v has
// moved there already (v < u): to the first of N, E, S, W that is free now, or hovers if none
// is. On the base, where L lands, it waits by a move off the field instead. Any other action
// stands. `moved` is the fleet with UAVs 0..u-1 moved in this step.
Action give_way(const FleetPresent& present, const FleetState& moved, int u, Action wanted);

}  // namespace farlab
