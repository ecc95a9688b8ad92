#pragma once

#include <vector>

#include "sim/forecast.h"

namespace farlab {

// Per cell, the tick by which at least `risk` of the forecast's members burn it (at least one
// member; from_tick() for cells burning now), kNeverBurns where fewer burn within the horizon:
// a fire that a route keeping clear of it meets in no more than `risk` of the futures, cell by
// cell.
std::vector<int> chance_constrained_fire(const Forecast& forecast, double risk);

}  // namespace farlab
