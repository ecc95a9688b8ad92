#pragma once

#include <vector>

#include "planners/parameter_schema.h"
#include "planners/reward_weights.h"

namespace farlab {

// The A2C planner's knobs. Defaults are the `tuned` preset; `paper` follows Eqs. 20-21 literally
// (docs/ddqn_a2c_ga.md).
struct A2cParams : RewardWeights {
  int episodes = 15000;                // training episodes when the budget names none
  int hidden_layers = 2;               // ReLU layers of each network
  int hidden_units = 64;               // width of each hidden layer
  double actor_learning_rate = 1e-3;   // beta of Eq. 20 (Adam step size)
  double critic_learning_rate = 1e-3;  // alpha of Eq. 21 (Adam step size)
  double gamma = 1.0;                  // discount of the returns (episodes end: the battery bounds them)
  int environments = 16;               // episodes stepped in lockstep, one batch per update
  int n_steps = 5;                     // steps per environment per update: n-step returns
  double entropy_coef = 1.0;           // weight of the policy's entropy bonus at the first episode
  double entropy_final = 0.0;          // the weight at the last episode (linear in between)
  double gradient_clip = 0.5;          // cap on each network's gradient norm; 0: none
  bool mask_actions = true;            // choose only moves that stay in the field off fire and obstacles, L on the base
  bool home_when_done = true;  // with mask_actions: once no PoI is waiting, only the way home (planners/action_mask.h)
  int eval_interval = 10;      // episodes between greedy evaluations for keep_best
  bool keep_best = true;       // act with the policy whose greedy episode earned the most so far
  bool distance_features = false;   // add flight distances to the waiting PoIs and home to the input
  bool observation_planes = false;  // the seven planes of SPEC section 4 in the input (false: the battery only)
  bool action_features = true;  // add per action its PoI class, steps closer to the next PoI and home, battery to spare
  bool fresh_fire = true;       // dynamic field: each training episode on another realisation of the fire
  double shaping = 0;           // weight of the potential-based shaping (planners/shaping_potential.h)
};

// The A2C parameters by name, with their ranges and docs.
const ParameterSchema<A2cParams>& a2c_parameters();
// tuned (the default), paper and dynamic (for spreading fire).
std::vector<PlannerPreset> a2c_presets();

}  // namespace farlab
