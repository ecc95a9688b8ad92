#pragma once

#include <cstdint>

#include "planners/oracle/route_problem.h"

namespace farlab {

// The priority rule of the exact searches over subsets (bit k is node k + 1): with
// `priority_first` a PoI may join only once every candidate of a higher class is in.
class ClassGate {
 public:
  ClassGate(const RouteProblem& problem, bool priority_first) : problem_(problem) {
    if (!priority_first) return;
    std::uint32_t high = 0, moderate = 0;
    for (int k = 0; k < static_cast<int>(problem.candidates.size()); ++k) {
      if (problem.risk(k + 1) == Risk::High) high |= 1u << k;
      if (problem.risk(k + 1) == Risk::Moderate) moderate |= 1u << k;
    }
    needed_before_[1] = high;
    needed_before_[2] = high | moderate;
  }

  // Whether bit `k` may join the PoIs of `mask`.
  bool allows(std::uint32_t mask, int k) const {
    const std::uint32_t need = needed_before_[static_cast<int>(problem_.risk(k + 1))];
    return (mask & need) == need;
  }

 private:
  const RouteProblem& problem_;
  std::uint32_t needed_before_[3] = {0, 0, 0};
};

}  // namespace farlab
