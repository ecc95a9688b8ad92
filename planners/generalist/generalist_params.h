#pragma once

#include <vector>

#include "planners/parameter_schema.h"

namespace farlab {

// The generalist's knobs. Its model is the one farlab ships (assets/models/generalist.json):
// a planner's parameters are numbers and flags, none a path.
struct GeneralistParams {
  int beam = 8;  // the beam search's width; 1 is the model's greedy route
  // On a static field, plan again from every present instead of flying the flight planned from
  // the start (a spreading fire is planned again at every step either way).
  bool replan = false;
};

// The generalist's parameters by name, with their ranges and docs.
const ParameterSchema<GeneralistParams>& generalist_parameters();
// beam (the default, 8 wide), wide (32) and greedy (a beam of one).
std::vector<PlannerPreset> generalist_presets();

}  // namespace farlab
