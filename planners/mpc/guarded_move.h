#pragma once

#include "planners/mpc/member_problems.h"

namespace farlab {

// The move from the present toward `target` (a cell: the next PoI, or the base) that is safe
// now and keeps a way home in at least 1 - risk of the members: the one that reaches `target`
// in the most members, then soonest on average. If no move keeps a way home that often, the one
// that keeps it in the most members, then home soonest. Land on the base ends the flight when
// `target` is the base; elsewhere it hovers, safe from the fire.
Action guarded_move(const Present& present, const MemberProblems& members, int target, double risk);

}  // namespace farlab
