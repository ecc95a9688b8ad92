#include "planners/a2c/a2c_params.h"

#include "planners/network_parameters.h"

namespace farlab {

const ParameterSchema<A2cParams>& a2c_parameters() {
  using P = A2cParams;
  static const ParameterSchema<A2cParams> schema(
      with_reward_weights<A2cParams>(with_network_input_parameters<A2cParams>({
          {"episodes", "training episodes when the budget names none", &P::episodes, 1, 100000000},
          {"hidden_layers", "hidden ReLU layers of each network", &P::hidden_layers, 1, 8},
          {"hidden_units", "width of each hidden layer", &P::hidden_units, 1, 4096},
          {"actor_learning_rate", "beta of Eq. 20: the policy network's Adam step", &P::actor_learning_rate, 0, 10},
          {"critic_learning_rate", "alpha of Eq. 21: the value network's Adam step", &P::critic_learning_rate, 0, 10},
          {"gamma", "discount factor", &P::gamma, 0, 1},
          {"environments", "episodes flown in lockstep", &P::environments, 1, 1024},
          {"n_steps", "steps per environment per update (n-step returns)", &P::n_steps, 1, 1000},
          {"entropy_coef", "weight of the entropy bonus at the first episode", &P::entropy_coef, 0, 100},
          {"entropy_final", "weight of the entropy bonus at the last episode, linear from entropy_coef",
           &P::entropy_final, 0, 100},
          {"gradient_clip", "cap on each network's gradient norm; 0: none", &P::gradient_clip, 0, 1e9},
          {"mask_actions", "choose only moves that stay in the field off fire and obstacles, L on the base",
           &P::mask_actions},
          {"eval_interval", "episodes between greedy evaluations (keep_best)", &P::eval_interval, 1, 1000000},
          {"keep_best", "act with the policy whose greedy episode earned the most", &P::keep_best},
      })));
  return schema;
}

std::vector<PlannerPreset> a2c_presets() {
  // paper: Eqs. 20-21 as written: the one-step TD error as the advantage, one episode at a time,
  // no entropy bonus or clipping; Table V's learning rate for both networks, Table III's
  // discount, on the observation of SPEC section 4. The paper gives no episode count; one update per step makes these
  // slow.
  return {{"tuned",
           "adds to Eqs. 20-21 action masks (never into fire, obstacles or off the field, L only on the base; only "
           "the way home once no PoI waits), per-action features (PoI class, steps closer to the next PoI and home, "
           "battery to spare) in place of the observation planes, 16 episodes in lockstep with 5-step returns, an "
           "entropy bonus, gradient clipping, Adam at 1e-3, and the policy whose greedy flight earned most kept "
           "(keep_best)",
           {}},
          {"paper",
           "Eqs. 20-21 as written, nothing added: the observation planes, one episode at a time, one-step TD "
           "advantages, no entropy bonus, masks or clipping, the final policy",
           {{"episodes", 5000},
            {"actor_learning_rate", 0.6},
            {"critic_learning_rate", 0.6},
            {"gamma", 0.97},
            {"environments", 1},
            {"n_steps", 1},
            {"entropy_coef", 0.0},
            {"entropy_final", 0.0},
            {"gradient_clip", 0.0},
            {"mask_actions", false},
            {"home_when_done", false},
            {"keep_best", false},
            {"observation_planes", true},
            {"action_features", false}}},
          // dynamic: for spreading fire (docs/dynamics.md): the observation with distances, shaping.
          {"dynamic",
           "for spreading fire: adds to Eqs. 20-21 flight distances beside the observation planes, potential-based "
           "reward shaping, a constant entropy bonus, tuned's lockstep episodes, masks (without the way home) and its "
           "kept best policy",
           {{"observation_planes", true},
            {"home_when_done", false},
            {"action_features", false},
            {"entropy_coef", 0.2},
            {"entropy_final", 0.2},
            {"distance_features", true},
            {"shaping", 1.0}}}};
}

}  // namespace farlab
