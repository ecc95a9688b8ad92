#pragma once

#include "planners/ddqn/ddqn_params.h"
#include "planners/ddqn/double_q_learner.h"
#include "planners/ddqn/n_step_buffer.h"
#include "planners/network_planner.h"

namespace farlab {

// Double DQN with prioritized experience replay (Sec. IV-D, Algorithm 2, Eqs. 16-19, Table V):
// epsilon-greedy episodes from the base, every step stored in the replay memory and followed by
// a gradient step on a prioritized batch; the target network is copied after each episode.
// Input: planners/network_input.h; rewards learnt from may be shaped (planners/shaping_potential.h).
// act() is the greedy argmax of Q over the allowed actions (ActionMask).
class DdqnPlanner final : public NetworkPlanner {
 public:
  // `values` of ddqn_parameters().
  DdqnPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed);

  std::string_view name() const override { return "ddqn"; }
  void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& saved) override;
  std::vector<std::string> extra_columns() const override { return {"loss", "greedy_reward"}; }

  const DdqnParams& params() const { return params_; }

 private:
  const nn::Mlp& trained() const override { return learner_.online(); }
  // The Q-value of each free cell's greedy action.
  void cell_values(const nn::Matrix& observations, const nn::Matrix& scores, CellOverlay& overlay) const override;
  Action explore_or_exploit(const Field& world, const EpisodeState& state, double epsilon);

  DdqnParams params_;
  DoubleQLearner learner_;
  NStepBuffer n_step_;
};

}  // namespace farlab
