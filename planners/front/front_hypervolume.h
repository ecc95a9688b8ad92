#pragma once

#include <span>

#include "planners/front/objective_point.h"

namespace farlab {

// The objective space of a field's front for hypervolumes, all objectives maximised as
// MORL-Baselines has them: (CR, EC, H - hr_first) against the reference point (0, 0, 0), i.e.
// CR 0, EC 0 and hr_first = H, the most steps a landing flight can take, which every HR visit
// is earlier than. A flight that visits no HR PoI sits on the reference (the worst on hr_first)
// and spans nothing; without the HR objective (no landing flight can visit an HR PoI) the space
// is (CR, EC) against (0, 0).
struct FrontSpace {
  bool hr_objective = false;
  int hr_reference = 0;  // H
};

FrontSpace front_space(const Params& params, bool hr_objective);
// The most steps (L included) a landing flight can take: the battery's and max_steps' bound.
int longest_landing(const Params& params);

double front_hypervolume(const FrontSpace& space, std::span<const ObjectivePoint> points);
double front_hypervolume(const FrontSpace& space, const ObjectivePoint& point);

}  // namespace farlab
