#pragma once

#include <array>
#include <span>

namespace farlab {

// The hypervolume of a set of points against a reference point, every objective maximised, as
// MORL-Baselines and MO-Gymnasium define it (pymoo's HV of the negated points): the measure of
// the region between the reference point and the points, i.e. of the vectors v with
// reference <= v <= some point. A point that is not better than the reference on every
// objective adds nothing. Exact up to rounding: 2-D by a sweep, 3-D by slicing the third
// objective at each point's value (O(n^2 log n), for fronts of a few thousand points).
double hypervolume(std::span<const std::array<double, 2>> points, const std::array<double, 2>& reference);
double hypervolume(std::span<const std::array<double, 3>> points, const std::array<double, 3>& reference);

}  // namespace farlab
