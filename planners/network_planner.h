#pragma once

#include "planners/action_mask.h"
#include "planners/network_input.h"
#include "planners/nn/mlp.h"
#include "planners/planner.h"
#include "planners/reward_weights.h"
#include "planners/training_fires.h"
#include "sim/random.h"

namespace farlab {

// What the network learners (DDQN, A2C) share. A network scores the five actions of a state
// from its input (planners/network_input.h): Q-values or policy logits. act() takes the best
// action the mask allows under the acting network, which is the trained network as it ended
// training or, with keep_best, the one whose greedy episode earned the most so far. Both
// learners' parameters include mask_actions, keep_best, eval_interval, distance_features,
// fresh_fire, shaping and the reward weights, read here.
class NetworkPlanner : public Planner {
 public:
  Action act(const Present& present) const override;
  // Per free cell the acting network's greedy action and the value cell_values() gives.
  CellOverlay inspect(const EpisodeState& state) const override;

  // Environment steps flown in training so far.
  long environment_steps() const { return steps_; }

 protected:
  NetworkPlanner(std::shared_ptr<const Field> field, PlannerValues values, std::uint64_t seed);

  // Writes the network input of the present into row `row` of `m`.
  void write_input(const Present& now, nn::Matrix& m, int row) const;
  // The shaping potential (planners/shaping_potential.h) of the present at the preset's weight; 0 without shaping.
  double potential(const Present& now) const;

  // The network being trained, whose scores pick actions.
  virtual const nn::Mlp& trained() const = 0;
  // inspect()'s value of each free cell from the observations of every cell (one row each) and
  // the acting network's scores of them, into `overlay.value`.
  virtual void cell_values(const nn::Matrix& observations, const nn::Matrix& scores, CellOverlay& overlay) const = 0;

  // The return of trained()'s greedy episode; adopts trained() for act() when keep_best and it
  // is at least the best so far.
  double evaluate_greedy();
  // Whether training episode `episode` (from 1) ends with a greedy evaluation.
  bool evaluates_after(int episode) const { return keep_best_.enabled && episode % keep_best_.eval_interval == 0; }
  // The end of a train() that trained `episodes`: act with the trained network, or with
  // keep_best evaluate it unless the last episode did.
  void finish_training(int episodes, bool evaluated_last);
  // save() of the shared state and the learner's own members.
  nlohmann::json save_with(nlohmann::json own) const;
  // load()'s shared part: the name and values, the counters, and the acting network, which must
  // fit trained(). Records are not saved; resumed schedules count from the saved episodes.
  void load_shared(const nlohmann::json& saved);

  // How the learner keeps its best network.
  struct KeepBest {
    bool enabled;
    int eval_interval;
  };
  const KeepBest keep_best_;
  TrainingFires training_fires_;  // what each training episode flies
  const double shaping_;
  const RewardWeights weights_;  // of the reward it learns from and keeps its best network by
  Rng rng_;
  ActionMask mask_;
  NetworkInput input_;
  nn::Mlp policy_;  // the network act() uses
  double best_return_;
  int episodes_done_ = 0;
  long steps_ = 0;

 private:
  nn::Matrix one_obs_;
  nn::MlpWorkspace ws_one_;
};

}  // namespace farlab
