#pragma once

#include "planners/oracle/route_problem.h"
#include "sim/random.h"

namespace farlab {

// A route of large return (RouteReturn) without a guarantee, for fields with too many PoIs for
// exact_return_route: the most-PoIs routes of heuristic_route (its first local optimum, the
// iterated one and the risk-first one),
// each also as route_actions flies it (so that it never earns less than the oracle's own flight
// with as many restarts), improved by moves judged on the return (insert, drop, exchange, Or-opt,
// 2-opt) under the battery, iterated from restarts / 10 perturbations of the best (iterated
// local search).
// Route::length is the flight's moves back to the base.
Route heuristic_return_route(const RouteProblem& problem, bool priority_first, int restarts, Rng& rng);

}  // namespace farlab
