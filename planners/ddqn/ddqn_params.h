#pragma once

#include <vector>

#include "planners/parameter_schema.h"
#include "planners/reward_weights.h"

namespace farlab {

// The DDQN planner's knobs. Defaults are the `tuned` preset; `paper` is Table V where it
// speaks (docs/ddqn_a2c_ga.md).
struct DdqnParams : RewardWeights {
  int episodes = 900;           // training episodes when the budget names none
  int hidden_layers = 2;        // ReLU layers between the observation and the five Q-values
  int hidden_units = 64;        // width of each hidden layer
  double learning_rate = 1e-3;  // Adam step size (Table V's 0.6 diverges; kept in `paper`)
  int n_steps = 5;              // steps per transition: n-step returns (1: Algorithm 2)
  double gamma = 1.0;           // discount of Eq. 19 (episodes end: the battery bounds them)
  int memory_capacity = 5000;   // Table V: max memory
  int batch_size = 64;          // Table V: 512
  int learn_start = 64;         // transitions stored before the first gradient step
  int train_every = 1;          // environment steps per gradient step
  int target_update_steps = 0;  // 0: Q' = Q after every episode (Table V); K > 0: every K steps
  double epsilon_start = 1.0;   // Table V: initial epsilon
  double epsilon_min = 0.005;   // Table V: minimum epsilon
  double epsilon_decay = 0.5;   // linear decay (Table V) over this fraction of the training episodes
  double per_alpha = 0.6;       // Eq. 17: degree of prioritisation (0: uniform replay)
  double per_beta = 0.4;        // importance-sampling exponent at the start, annealed to 1
  double per_epsilon = 0.01;    // added to |TD error| (Eq. 16) so that no transition becomes undrawable
  double huber_delta = 1.0;     // Huber loss threshold; 0: the squared loss of Eq. 18
  double gradient_clip = 10.0;  // cap on the gradient's global norm; 0: none
  bool mask_actions = true;     // choose only moves that stay in the field and off fire and obstacles, L on the base
  bool home_when_done = true;   // with mask_actions: once no PoI is waiting, only the way home (planners/action_mask.h)
  int eval_interval = 10;       // episodes between greedy evaluations for keep_best
  bool keep_best = true;        // act with the network whose greedy episode earned the most so far
  bool distance_features = false;   // add flight distances to the waiting PoIs and home to the input
  bool observation_planes = false;  // the seven planes of SPEC section 4 in the input (false: the battery only)
  bool action_features = true;  // add per action its PoI class, steps closer to the next PoI and home, battery to spare
  bool fresh_fire = true;       // dynamic field: each training episode on another realisation of the fire
  double shaping = 0;           // weight of the potential-based shaping (planners/shaping_potential.h)
};

// The DDQN parameters by name, with their ranges and docs.
const ParameterSchema<DdqnParams>& ddqn_parameters();
// tuned (the default), paper and dynamic (for spreading fire).
std::vector<PlannerPreset> ddqn_presets();

}  // namespace farlab
