#pragma once

#include <vector>

#include "planners/oracle/timed_problem.h"
#include "sim/forecast.h"

namespace farlab {

// The forecast's members as route problems (SPEC section 11): member m's fire planned on from
// the present, and which of its candidates stands on each cell.
class MemberProblems {
 public:
  MemberProblems(const Present& present, const Forecast& forecast);

  int size() const { return static_cast<int>(problems_.size()); }
  const TimedProblem& problem(int member) const { return problems_[member]; }
  // Member `member`'s candidate on `cell`, -1 if none: in that member the PoI there is lost, or
  // out of reach of any flight that lands.
  int candidate_at(int member, int cell) const { return candidate_at_[member][cell]; }

 private:
  std::vector<TimedProblem> problems_;
  std::vector<std::vector<int>> candidate_at_;
};

}  // namespace farlab
