#pragma once

#include <memory>
#include <span>
#include <vector>

#include "planners/action_mask.h"
#include "planners/ddqn/ddqn_params.h"
#include "planners/network_input.h"
#include "planners/nn/adam.h"
#include "planners/nn/mlp.h"
#include "planners/replay/prioritized_replay.h"
#include "sim/episode.h"

namespace farlab {

// One stored step (Algorithm 2 line 12). States, not observations, are kept: an EpisodeState
// is a few dozen bytes and its network input is rewritten into the batch when drawn, so a
// memory of 100000 costs megabytes, not gigabytes. `world` is the field it was flown on (another
// realisation of the fire with fresh_fire), shared by the steps of its episode.
struct Transition {
  std::shared_ptr<const Field> world;
  EpisodeState state;
  EpisodeState next;
  Action action = Action::Land;
  float reward = 0;  // n-step: the discounted sum of the rewards up to `next`
  bool terminal = false;
  float discount = 0;  // what the target's Q-value of `next` is weighted by: gamma^n
};

// The learning half of DDQN: the online network Q(.; theta), the target network Q'(.; theta'),
// the prioritized replay memory and the Double-DQN gradient step (Eqs. 16-19).
class DoubleQLearner {
 public:
  DoubleQLearner(const NetworkInput& input, const ActionMask& mask, const DdqnParams& params, Rng& rng);

  // Stores a transition at the largest priority so far (Algorithm 2 line 12).
  void remember(const Transition& t);
  int memory_size() const { return replay_.size(); }

  // One gradient step on a prioritized batch (lines 13-17); returns the batch's mean weighted
  // loss. Precondition: memory_size() > 0.
  float update(double beta, Rng& rng);
  // Q' = Q (line 21).
  void sync_target() { target_.parameters() = online_.parameters(); }

  // The online network's Q-values of one state on `world`, into `q` (kActionCount values).
  void q_values(const Field& world, const EpisodeState& state, std::span<float> q);
  // Argmax over the actions allowed in `state` on `world` of a row of Q-values.
  Action best_action(const Field& world, const EpisodeState& state, const float* q) const;

  nn::Mlp& online() { return online_; }
  const nn::Mlp& online() const { return online_; }
  nn::Mlp& target() { return target_; }
  const nn::Mlp& target() const { return target_; }
  nn::Adam& optimizer() { return adam_; }
  const nn::Adam& optimizer() const { return adam_; }

 private:
  void write_row(nn::Matrix& m, int row, const Field& world, const EpisodeState& s) const;

  // Inputs of at most this many floats are written once, when stored, and kept beside their
  // transitions (the action features take two BFS a row); larger ones, the observation planes,
  // are rewritten from the states when drawn, so that the memory stays small.
  static constexpr int kKeptInputSize = 64;

  const NetworkInput* input_;
  const ActionMask* mask_;
  float huber_delta_, gradient_clip_;
  nn::Mlp online_, target_;
  nn::Adam adam_;
  PrioritizedReplay replay_;
  std::vector<Transition> memory_;
  bool keeps_inputs_;
  nn::Matrix kept_state_inputs_, kept_next_inputs_;  // one row per memory slot when keeps_inputs_

  // Reused every step: nothing is allocated per sample.
  std::vector<int> slots_;
  std::vector<float> weights_;
  nn::Matrix obs_, next_obs_, q_gradient_, one_obs_;
  nn::MlpWorkspace ws_q_, ws_next_online_, ws_next_target_, ws_one_;
  nn::Vector gradient_;
};

// Layer widths of a Q-network: the input, hidden layers, one Q-value per action.
std::vector<int> q_network_sizes(const NetworkInput& input, int hidden_layers, int hidden_units);

}  // namespace farlab
