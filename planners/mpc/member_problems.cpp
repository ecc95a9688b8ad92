#include "planners/mpc/member_problems.h"

namespace farlab {

MemberProblems::MemberProblems(const Present& present, const Forecast& forecast) {
  problems_.reserve(forecast.members());
  candidate_at_.reserve(forecast.members());
  for (int m = 0; m < forecast.members(); ++m) {
    const std::span<const int> fire = forecast.ignition_ticks(m);
    const TimedProblem& p =
        problems_.emplace_back(present, std::vector<int>(fire.begin(), fire.end()), TimedProblem::Candidates::Waiting);
    std::vector<int>& at = candidate_at_.emplace_back(present.field().cell_count(), -1);
    for (int k = 0; k < p.candidate_count(); ++k) at[p.candidate_cell(k)] = k;
  }
}

}  // namespace farlab
