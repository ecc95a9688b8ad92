#pragma once

#include <cstdint>
#include <vector>

#include "planners/oracle/route_problem.h"

namespace farlab {

// The return (Eqs. 10-14) of a landing flight on a static field, from its PoI order alone. A
// step that neither visits nor lands earns r_pow (Eq. 14, negative), a visit Eq. 13 and the
// landing Eq. 11; hovering, leaving the field and colliding earn r_pow or r_col <= 0 and stay
// put, so the best flight through an order flies it by the shortest legs (LegLengths): its
// return is visits + 2 k + r_pow (length - k) for k PoIs and `length` moves.
class RouteReturn {
 public:
  explicit RouteReturn(const RouteProblem& problem);

  // Eq. 13's reward of visiting `node` after `low_visited` LR PoIs, in halves (all are whole).
  std::uint32_t visit_halves(int node, int low_visited) const;
  // The return of a flight of `length` moves visiting `visits` PoIs worth `halves` in all.
  double of(std::uint32_t halves, int visits, int length) const;
  // The return of the flight through `order` (PoI nodes) of `length` moves.
  double of(const std::vector<int>& order, int length) const;

 private:
  const RouteProblem& problem_;
  int low_ = 0;  // N_LR at the start: every LR PoI of the field, reachable or not
};

}  // namespace farlab
