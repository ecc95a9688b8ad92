#pragma once

#include "planners/oracle/route_problem.h"
#include "sim/random.h"

namespace farlab {

// A strong route without a guarantee, for fields with too many PoIs for exact_route:
// cheapest insertion under the battery, then 2-opt, Or-opt, insertion and exchange moves,
// iterated from `restarts` random perturbations of the best route found (iterated local search).
Route heuristic_route(const RouteProblem& problem, bool priority_first, int restarts, Rng& rng);

}  // namespace farlab
