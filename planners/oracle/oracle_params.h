#pragma once

#include <vector>

#include "planners/parameter_schema.h"

namespace farlab {

// The oracle's knobs.
struct OracleParams {
  bool priority_first = false;  // every HR before any MR before any LR, as the reward intends
  int exact_limit = 20;         // exact search up to this many PoIs, heuristic beyond
  int restarts = 300;           // perturbations the heuristic tries
};

// The oracle's parameters by name, with their ranges and docs.
const ParameterSchema<OracleParams>& oracle_parameters();
// best (the default) and priority.
std::vector<PlannerPreset> oracle_presets();

}  // namespace farlab
