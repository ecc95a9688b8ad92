#pragma once

#include <vector>

#include "planners/oracle/timed_problem.h"
#include "sim/forecast.h"

namespace farlab {

// The forecast's members as problems to fly orders on (SPEC section 11): member m's fire from
// the present, every waiting PoI a candidate, and which candidate stands on each cell.
class MemberProblems {
 public:
  MemberProblems(const Present& present, const Forecast& forecast);

  int size() const { return static_cast<int>(problems_.size()); }
  const TimedProblem& problem(int member) const { return problems_[member]; }
  // Member `member`'s candidate on `cell`, -1 if no PoI waits there.
  int candidate_at(int member, int cell) const { return candidate_at_[member][cell]; }

 private:
  std::vector<TimedProblem> problems_;
  std::vector<std::vector<int>> candidate_at_;
};

}  // namespace farlab
