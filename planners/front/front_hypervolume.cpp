#include "planners/front/front_hypervolume.h"

#include <algorithm>
#include <array>
#include <vector>

#include "planners/front/hypervolume.h"
#include "planners/front/landing_bound.h"

namespace farlab {

int longest_landing(const Params& params) { return std::max(0, most_moves(params, 0)) + 1; }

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
