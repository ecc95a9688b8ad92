#pragma once

#include <vector>

#include "planners/parameter_schema.h"

namespace farlab {

// The parameters of the network input (planners/network_input.h), of the shaping
// (planners/shaping_potential.h) and of the mask's way home (planners/action_mask.h) that DDQN and
// A2C share, read by NetworkPlanner, for the end of each learner's schema.
template <typename Params>
std::vector<typename ParameterSchema<Params>::Binding> network_input_parameters() {
  using P = Params;
  return {
      {"distance_features", "add flight distances to the waiting PoIs and home to the network input",
       &P::distance_features},
      {"observation_planes",
       "give the network the seven observation planes of SPEC section 4 (false: only the battery of them)",
       &P::observation_planes},
      {"action_features",
       "add per action the class of the PoI it visits, the steps it gets closer to the next PoI and home, and "
       "the battery to spare",
       &P::action_features},
      {"home_when_done",
       "with mask_actions: once no PoI is waiting (visited or lost), only the moves a step closer to "
       "the base and L on it",
       &P::home_when_done},
      {"fresh_fire",
       "dynamic field: train each episode on another realisation of the fire, drawn from the planner's seed "
       "(SPEC section 11); false: the field's own",
       &P::fresh_fire},
      {"shaping", "weight of the potential-based shaping (visits and distance to the next PoI); 0: none", &P::shaping,
       0, 1000},
  };
}

// A learner's own bindings followed by the shared ones.
template <typename Params>
std::vector<typename ParameterSchema<Params>::Binding> with_network_input_parameters(
    std::vector<typename ParameterSchema<Params>::Binding> own) {
  for (auto& b : network_input_parameters<Params>()) own.push_back(std::move(b));
  return own;
}

}  // namespace farlab
