#pragma once

#include <vector>

#include "planners/parameter_schema.h"

namespace farlab {

// The knobs of mpc: how large a forecast it draws and how much of it a plan may ignore.
struct MpcParams {
  int members = 64;  // forecast members drawn at each decision
  // The chance the way home may close: every action keeps a way home on the fire by which at
  // least `risk` of the members burn each cell.
  double risk = 0.01;
  // The route to the PoIs is planned on the fire by which at least `route_risk` of the members
  // burn each cell. Above `risk` it may be bolder, as a route that meets the fire costs time,
  // never a collision (the fire of the moment is seen before every move); measured, the
  // bolder route wavers against the way home and rescues less (docs/mpc.md).
  double route_risk = 0.01;
  bool priority_first = false;  // every HR before any MR before any LR
  int exact_limit = 8;          // exact search up to this many PoIs, heuristic beyond
};

// mpc's parameters by name, with their ranges and docs.
const ParameterSchema<MpcParams>& mpc_parameters();
// chance (the default: one fire), split (the route on the median fire) and bold (split, a way
// home kept in 80 % of the members only).
std::vector<PlannerPreset> mpc_presets();

}  // namespace farlab
