#include "planners/oracle/timed_route.h"

#include <algorithm>

namespace farlab {

TimedRoute timed_route(const TimedProblem& problem, bool priority_first, int exact_limit) {
  return problem.candidate_count() <= std::min(exact_limit, kMaxTimedExactPois)
             ? exact_timed_route(problem, priority_first)
             : heuristic_timed_route(problem, priority_first);
}

}  // namespace farlab
