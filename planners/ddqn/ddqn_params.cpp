#include "planners/ddqn/ddqn_params.h"

#include "planners/network_parameters.h"

namespace farlab {

const ParameterSchema<DdqnParams>& ddqn_parameters() {
  using P = DdqnParams;
  static const ParameterSchema<DdqnParams> schema(
      with_reward_weights<DdqnParams>(with_network_input_parameters<DdqnParams>({
          {"episodes", "training episodes when the budget names none", &P::episodes, 1, 100000000},
          {"hidden_layers", "hidden ReLU layers of the Q-network", &P::hidden_layers, 1, 8},
          {"hidden_units", "width of each hidden layer", &P::hidden_units, 1, 4096},
          {"learning_rate", "Adam step size (Table V: 0.6, which diverges)", &P::learning_rate, 0, 10},
          {"gamma", "discount factor of Eq. 19", &P::gamma, 0, 1},
          {"n_steps", "steps folded into one transition: n-step returns (1: Algorithm 2)", &P::n_steps, 1, 1000},
          {"memory_capacity", "replay memory size (Table V: 5000)", &P::memory_capacity, 1, 2000000},
          {"batch_size", "transitions per gradient step (Table V: 512)", &P::batch_size, 1, 65536},
          {"learn_start", "transitions stored before the first gradient step", &P::learn_start, 1, 2000000},
          {"train_every", "environment steps per gradient step", &P::train_every, 1, 1000000},
          {"target_update_steps", "0: copy Q to Q' after every episode (Table V); K: every K steps",
           &P::target_update_steps, 0, 100000000},
          {"epsilon_start", "initial exploration rate (Table V: 1)", &P::epsilon_start, 0, 1},
          {"epsilon_min", "minimum exploration rate (Table V: 0.005)", &P::epsilon_min, 0, 1},
          {"epsilon_decay", "linear epsilon decay over this fraction of the training episodes", &P::epsilon_decay, 0,
           1},
          {"per_alpha", "prioritisation exponent of Eq. 17 (0: uniform replay)", &P::per_alpha, 0, 10},
          {"per_beta", "importance-sampling exponent at the start, annealed to 1", &P::per_beta, 0, 1},
          {"per_epsilon", "added to |TD error| in Eq. 16", &P::per_epsilon, 1e-12, 1e6},
          {"huber_delta", "Huber loss threshold; 0: the squared loss of Eq. 18", &P::huber_delta, 0, 1e6},
          {"gradient_clip", "cap on the gradient's global norm; 0: none", &P::gradient_clip, 0, 1e9},
          {"mask_actions", "choose only moves that stay in the field off fire and obstacles, L on the base",
           &P::mask_actions},
          {"eval_interval", "episodes between greedy evaluations (keep_best)", &P::eval_interval, 1, 1000000},
          {"keep_best", "act with the network whose greedy episode earned the most", &P::keep_best},
      })));
  return schema;
}

std::vector<PlannerPreset> ddqn_presets() {
  // paper: Table V; what it does not give: Table III's discount, the squared loss of Eq. 18, no
  // masking, no clipping, and the final network (no snapshot selection); Algorithm 2's one-step
  // target on the observation of SPEC section 4. The paper gives no
  // episode count; at batch 512 every step, 300 already take minutes.
  return {{"tuned",
           "adds to Algorithm 2 action masks (never into fire, obstacles or off the field, L only on the base; only "
           "the way home once no PoI waits), per-action features (PoI class, steps closer to the next PoI and home, "
           "battery to spare) in place of the observation planes, 5-step returns, the Huber loss, gradient clipping, "
           "Adam at 1e-3 on batches of 64, and the network whose greedy flight earned most kept (keep_best)",
           {}},
          {"paper",
           "Table V where it speaks, nothing added: the observation planes, one-step targets, the squared loss, no "
           "masks, no clipping, the final network",
           {{"episodes", 300},
            {"learning_rate", 0.6},
            {"batch_size", 512},
            {"learn_start", 512},
            {"memory_capacity", 5000},
            {"gamma", 0.97},
            {"huber_delta", 0.0},
            {"gradient_clip", 0.0},
            {"mask_actions", false},
            {"home_when_done", false},
            {"keep_best", false},
            {"n_steps", 1},
            {"observation_planes", true},
            {"action_features", false}}},
          // dynamic: for spreading fire (docs/dynamics.md): the observation with distances, shaping, 5-step
          // targets, the discount of 0.99.
          {"dynamic",
           "for spreading fire: adds to Algorithm 2 flight distances beside the observation planes, potential-based "
           "reward shaping, 5-step returns, tuned's masks (without the way home) and its kept best network",
           {{"observation_planes", true},
            {"home_when_done", false},
            {"action_features", false},
            {"gamma", 0.99},
            {"distance_features", true},
            {"shaping", 1.0}}}};
}

}  // namespace farlab
