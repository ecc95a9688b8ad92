#pragma once

#include <vector>

#include "planners/parameter_schema.h"

namespace farlab {

// The knobs of mpc: how large a forecast it draws and how much of it a plan may ignore.
struct MpcParams {
  int members = 64;  // forecast members drawn at each decision
  // The share of the members in which a move may close the way home: every move keeps one in
  // at least 1 - risk of them.
  double risk = 0.01;
  // The share of the members in which the route chosen may fail to land, flown as planned.
  double route_risk = 0.01;
  // Candidate routes are planned on the fires of this many members (and on the median and the
  // chance-constrained fires), then judged on every member.
  int route_members = 12;
  bool priority_first = false;  // every HR before any MR before any LR
  int exact_limit = 8;          // exact search up to this many PoIs, heuristic beyond
};

// mpc's parameters by name, with their ranges and docs.
const ParameterSchema<MpcParams>& mpc_parameters();
// average (the default), chance (the chance-constrained and median routes only) and bold (a
// way home kept in 80 % of the members only).
std::vector<PlannerPreset> mpc_presets();

}  // namespace farlab
