#pragma once

#include <vector>

#include "planners/parameter_schema.h"

namespace farlab {

// The oracle's knobs.
struct OracleParams {
  bool priority_first = false;  // every HR before any MR before any LR, as the reward intends
  // The largest return (Eqs. 10-14, SPEC section 12) instead of the most PoIs, then the fewest
  // steps; on a spreading fire it plans the timed routes as without (docs/planners.md).
  bool best_return = false;
  int exact_limit = 20;  // exact search up to this many PoIs, heuristic beyond
  int restarts = 300;    // perturbations the heuristic tries
  // On a fleet (SPEC section 10): the exact split of the PoIs among the UAVs up to this many.
  int fleet_exact_limit = 16;
  // On a dynamic field (SPEC section 7): plan with the fire's realisation (the ceiling), or
  // with the fire as it burns at the moment of planning.
  bool forecast = true;
  // On a dynamic field: plan again at every fire tick from the state of the moment. Without
  // forecast and replan, one plan on the fire of the start, flown as it is.
  bool replan = false;
};

// The oracle's parameters by name, with their ranges and docs.
const ParameterSchema<OracleParams>& oracle_parameters();
// best (the default), return (the largest return), priority (risk first, on the fire of the
// moment) and replan (no forecast).
std::vector<PlannerPreset> oracle_presets();

}  // namespace farlab
