#include "planners/oracle/subset_routes.h"

#include <bit>

namespace farlab {

SubsetRoutes::SubsetRoutes(const RouteProblem& problem)
    : problem_(problem), n_(static_cast<int>(problem.candidates.size())) {
  const std::uint32_t masks = std::uint32_t{1} << n_;
  const auto& d = problem.distance;
  best_.assign(static_cast<std::size_t>(masks) * n_, kUnreachedSteps);
  previous_.assign(best_.size(), -1);
  length_.assign(masks, kNoRoute);
  last_.assign(masks, -1);
  length_[0] = 0;
  for (int k = 0; k < n_; ++k)
    best_[(std::size_t{1} << k) * n_ + k] = static_cast<std::uint16_t>(d[0][k + 1]);
  for (std::uint32_t mask = 1; mask < masks; ++mask) {
    const int count = std::popcount(mask);
    for (std::uint32_t in = mask; in; in &= in - 1) {
      const int last = std::countr_zero(in);
      const std::size_t state = static_cast<std::size_t>(mask) * n_ + last;
      const int here = best_[state];
      // More PoIs only lengthen the flight: a state that cannot get home now never will.
      const int home = here + d[last + 1][0];
      if (here == kUnreachedSteps || !problem.lands(home, count)) continue;
      if (length_[mask] == kNoRoute || home < length_[mask]) {
        length_[mask] = home;
        last_[mask] = static_cast<std::int8_t>(last);
      }
      for (std::uint32_t open = (masks - 1) & ~mask; open; open &= open - 1) {
        const int next = std::countr_zero(open);
        const int leg = d[last + 1][next + 1];
        const std::size_t slot = static_cast<std::size_t>(mask | (std::uint32_t{1} << next)) * n_ + next;
        if (here + leg < best_[slot]) {
          best_[slot] = static_cast<std::uint16_t>(here + leg);
          previous_[slot] = static_cast<std::int8_t>(last);
        }
      }
    }
  }
}

std::vector<int> SubsetRoutes::order(std::uint32_t mask) const {
  std::vector<int> order;
  for (int last = last_[mask]; last >= 0;) {
    order.insert(order.begin(), problem_.candidates[last]);
    const int before = previous_[static_cast<std::size_t>(mask) * n_ + last];
    mask &= ~(std::uint32_t{1} << last);
    last = before;
  }
  return order;
}

}  // namespace farlab
