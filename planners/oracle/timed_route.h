#pragma once

#include "planners/oracle/timed_problem.h"

namespace farlab {

// The most candidates the exact search takes on a spreading fire: its table holds 2^n * n
// entries and each entry costs a breadth-first search of the grid.
inline constexpr int kMaxTimedExactPois = 16;

// The best route exactly: Held-Karp over (routed set, last PoI) keeping the earliest time.
// The fire does not depend on the UAV, a burning cell stays burning and hovering is safe, so
// arriving earlier never hurts and the earliest time dominates; energy follows from the steps
// and the visits. With `priority_first`, every HR before any MR before any LR (the classes of
// the problem's start). Precondition: candidate_count() <= kMaxTimedExactPois.
TimedRoute exact_timed_route(const TimedProblem& problem, bool priority_first);

// A strong route without a guarantee, for more candidates: the earliest reachable PoI that
// still lets the UAV home, repeatedly, then insertion, relocation and exchange moves, each
// route timed on the fire.
TimedRoute heuristic_timed_route(const TimedProblem& problem, bool priority_first);

// The earliest reachable PoI that still lets the UAV home, again and again: quick, for acting
// off the planned flight.
TimedRoute greedy_timed_route(const TimedProblem& problem, bool priority_first);

// The exact route up to `exact_limit` candidates (at most kMaxTimedExactPois), the heuristic's
// beyond.
TimedRoute timed_route(const TimedProblem& problem, bool priority_first, int exact_limit);

// Whether `order` (candidates) takes a PoI of a lower class only once every candidate of the
// higher classes is in it.
bool respects_timed_priority(const TimedProblem& problem, const std::vector<int>& order);

}  // namespace farlab
