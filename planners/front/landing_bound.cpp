#include "planners/front/landing_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planners/route_flight.h"

namespace farlab {

int most_moves(const Params& params, int visits) {
  if (!route_lands(params, 0, visits)) return -1;
  // The battery's bound from its quotient, then stepped to route_lands' exact edge.
  const double quotient = std::floor((params.CE - visits * params.alpha) / params.E_base);
  int moves = static_cast<int>(std::clamp(quotient, 0.0, static_cast<double>(std::numeric_limits<int>::max() / 2)));
  if (params.max_steps) moves = std::min(moves, std::max(0, *params.max_steps - 1));
  while (moves > 0 && !route_lands(params, moves, visits)) --moves;
  while (route_lands(params, moves + 1, visits)) ++moves;
  return moves;
}

}  // namespace farlab
