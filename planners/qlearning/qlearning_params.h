#pragma once

#include <vector>

#include "planners/parameter_schema.h"
#include "planners/reward_weights.h"

namespace farlab {

// The knobs of tabular Q-learning (Algorithm 1). Defaults are Table III: the `paper` preset. The
// reward weights reweigh what it learns from (and what replay_best and polish compare).
struct QLearningParams : RewardWeights {
  double learning_rate = 0.001;  // alpha of Eq. 15
  double discount = 0.97;        // gamma of Eq. 15
  double epsilon_start = 1.0;    // Eq. 1
  double epsilon_min = 0.001;
  double epsilon_decay = 0.9996;  // per episode
  int episodes = 20000;           // the default budget
  double optimism = 0;            // a new state's Q starts at optimism * 2 (k + 1): landing (Eq. 11) with one PoI more
  double guide = 0;               // minus guide * steps to the nearest unvisited PoI (or home) where an action leads
  bool mask_useless = false;      // never fly out of the field, into fire or obstacles, or L off the base
  bool backward_replay = false;   // after each episode, apply Eq. 15 again from its last step to its first
  double homing = 0;         // per exploring step, the chance to fly straight home and land for the rest of the episode
  bool replay_best = false;  // after each episode, also replay the best episode so far backwards
  bool fire_tick = true;     // on a dynamic field the state holds the fire tick
  int time_bucket = 0;       // elsewhere, k > 0: the state holds steps / k, a bucket of the battery spent
  bool fresh_fire = true;    // on a dynamic field each episode flies another realisation of the fire
  int fire_pool = 1000;      // with fresh_fire: 0, a new realisation every episode; k, episode e flies the (e mod k)-th
  bool polish = false;       // on a static field, after training: improve the best flight's PoI order by local search
  int polish_flights = 20000;  // with polish: the most candidate flights it flies
  int polish_restarts = 0;     // with polish: perturbations of the best order, each searched again
};

// The Q-learning parameters by name, with their ranges and docs.
const ParameterSchema<QLearningParams>& qlearning_parameters();
// tuned (the default) and paper.
std::vector<PlannerPreset> qlearning_presets();

}  // namespace farlab
