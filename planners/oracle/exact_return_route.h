#pragma once

#include "planners/oracle/leg_lengths.h"
#include "planners/oracle/route_problem.h"

namespace farlab {

// The route of the largest return (RouteReturn) exactly: Held-Karp over (PoIs visited, last
// PoI). Eq. 13 pays a visit by the PoI's class and the LR PoIs visited before it, which the
// visited set fixes, so a state's future does not depend on the order that reached it; but the
// battery does depend on that order's steps, so each state keeps every route into it that no
// other beats on both the visit rewards and the steps (a shorter route with less reward may be
// the one that still has room for another PoI). With `priority_first`, only routes that take
// every HR before any MR before any LR. Each leg is as long as `legs` says: a flight through the
// route crosses no PoI out of its order. Route::length is the flight's moves back to the base.
// Precondition: problem.candidates.size() <= kMaxExactPois.
Route exact_return_route(const RouteProblem& problem, LegLengths& legs, bool priority_first);

}  // namespace farlab
