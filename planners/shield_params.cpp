#include "planners/shield_params.h"

namespace farlab {

const ParameterSpecs& shield_parameter_specs() {
  static const ShieldParams defaults;
  static const ParameterSpecs specs{
      {"shield",
       "on a spreading fire, fly the policy's action only if it keeps a way home (SPEC section 11), else the "
       "action that keeps one in the most forecast members",
       defaults.shield, 0, 1},
      {"shield_risk",
       "with shield: the risk of a flight losing its way home, shared among the fire ticks its battery reaches "
       "(the share of the forecast's members at each step: shield_risk / those ticks)",
       defaults.shield_risk, 0, 1},
      {"shield_members", "with shield: the forecast's members, drawn afresh at every step", defaults.shield_members, 1,
       100000},
  };
  return specs;
}

ShieldParams shield_params(const PlannerValues& values) {
  return {std::get<bool>(values.value("shield")), std::get<double>(values.value("shield_risk")),
          std::get<int>(values.value("shield_members"))};
}

}  // namespace farlab
