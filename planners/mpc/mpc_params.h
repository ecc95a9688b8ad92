#pragma once

#include <vector>

#include "planners/parameter_schema.h"

namespace farlab {

// The knobs of mpc: how large a forecast it draws and how much of it a plan may ignore.
struct MpcParams {
  int members = 64;  // forecast members drawn at each decision
  // The chance a flight may find its way closed: it plans its moves on the fire by which at
  // least `risk` of the members burn each cell.
  double risk = 0.01;
  // The chance a PoI it heads for may be lost on the way: it counts a waiting PoI lost at the
  // tick by which at least `poi_risk` of the members burn its cell.
  double poi_risk = 0.5;
  bool priority_first = false;  // every HR before any MR before any LR
  int exact_limit = 8;          // exact search up to this many PoIs, heuristic beyond
};

// mpc's parameters by name, with their ranges and docs.
const ParameterSchema<MpcParams>& mpc_parameters();
// chance (the default) and cautious (PoIs given up as soon as the way through the fire is).
std::vector<PlannerPreset> mpc_presets();

}  // namespace farlab
