#pragma once

#include <memory>

#include "planners/action_mask.h"
#include "planners/ddqn/ddqn_params.h"
#include "planners/ddqn/double_q_learner.h"
#include "planners/planner.h"

namespace farlab {

// Double DQN with prioritized experience replay (Sec. IV-D, Algorithm 2, Eqs. 16-19, Table V):
// epsilon-greedy episodes from the base, every step stored in the replay memory and followed by
// a gradient step on a prioritized batch; the target network is copied after each episode.
// Input: the observation planes of SPEC section 4 (sim/observation.h), nothing else.
// act() is the greedy argmax of Q over the allowed actions (ActionMask).
class DdqnPlanner final : public Planner {
 public:
  DdqnPlanner(std::shared_ptr<const Field> field, std::uint64_t seed, std::string_view preset);

  std::string_view name() const override { return "ddqn"; }
  void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) override;
  Action act(const EpisodeState& state) const override;
  Inspection inspect(const EpisodeState& state) const override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& saved) override;
  std::vector<std::string> extra_columns() const override { return {"loss", "greedy_reward"}; }

  const DdqnParams& params() const { return params_; }
  // Environment steps flown in training so far.
  long environment_steps() const { return total_steps_; }
  // tuned (the default) and paper.
  static std::vector<std::string> presets() { return {"tuned", "paper"}; }

 private:
  // A fresh learner from the current parameters and the seed (the first train() or a load()).
  void rebuild();
  Action explore_or_exploit(const EpisodeState& state, double epsilon);
  // The return of the online network's greedy episode; adopts it for act() when keep_best
  // and it is at least the best so far.
  double evaluate_greedy();

  DdqnParams params_;
  Rng rng_;
  std::unique_ptr<ActionMask> mask_;
  std::unique_ptr<DoubleQLearner> learner_;
  nn::Mlp policy_;  // the network act() uses
  double best_return_;
  long total_steps_ = 0;
  int episodes_done_ = 0;
  bool started_ = false;  // trained or loaded: the architecture is fixed from then on
};

}  // namespace farlab
