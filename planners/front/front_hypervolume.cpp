#include "planners/front/front_hypervolume.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "planners/front/hypervolume.h"
#include "planners/route_flight.h"

namespace farlab {

int longest_landing(const Params& params) {
  // The battery's bound from its quotient, then stepped to the exact edge of route_lands.
  const double quotient = std::floor((params.CE - kEmptyBattery) / params.E_base);
  int moves = static_cast<int>(std::clamp(quotient, 0.0, static_cast<double>(std::numeric_limits<int>::max() / 2)));
  if (params.max_steps) moves = std::min(moves, std::max(0, *params.max_steps - 1));
  while (moves > 0 && !route_lands(params, moves, 0)) --moves;
  while (route_lands(params, moves + 1, 0)) ++moves;
  return moves + 1;
}

FrontSpace front_space(const Params& params, bool hr_objective) { return {hr_objective, longest_landing(params)}; }

double front_hypervolume(const FrontSpace& space, std::span<const ObjectivePoint> points) {
  if (!space.hr_objective) {
    std::vector<std::array<double, 2>> v;
    for (const ObjectivePoint& p : points) v.push_back({p.coverage, p.energy});
    return hypervolume(v, {0, 0});
  }
  std::vector<std::array<double, 3>> v;
  for (const ObjectivePoint& p : points)
    v.push_back({p.coverage, p.energy, space.hr_reference - p.hr_first().value_or(space.hr_reference)});
  return hypervolume(v, {0, 0, 0});
}

double front_hypervolume(const FrontSpace& space, const ObjectivePoint& point) {
  return front_hypervolume(space, std::span<const ObjectivePoint>(&point, 1));
}

}  // namespace farlab
