#pragma once

#include "planners/oracle/route_problem.h"

namespace farlab {

// The most candidates the exact search takes: its table holds 2^n * n entries.
inline constexpr int kMaxExactPois = 22;

// The best route exactly: Held-Karp dynamic programming over subsets of PoIs (orienteering
// with the battery as budget); most PoIs, then fewest steps. With `priority_first`, only
// routes that take every HR before any MR before any LR.
// Precondition: problem.candidates.size() <= kMaxExactPois.
Route exact_route(const RouteProblem& problem, bool priority_first);

}  // namespace farlab
