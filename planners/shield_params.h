#pragma once

#include "planners/parameter_spec.h"

namespace farlab {

// The way-home shield's knobs (SPEC section 11), every planner's: each planner's parameter spec
// ends with them (ParameterSchema adds them), so they are set like any other (--set shield=false).
struct ShieldParams {
  bool shield = true;         // on a spreading fire, take only actions that keep a way home while any does
  double shield_risk = 0.01;  // a flight's risk of losing its way home, shared among the ticks ahead
  int shield_members = 100;   // the forecast's members
};

// The specs of ShieldParams' members, in that order.
const ParameterSpecs& shield_parameter_specs();
// The shield's values among a planner's.
ShieldParams shield_params(const PlannerValues& values);

}  // namespace farlab
