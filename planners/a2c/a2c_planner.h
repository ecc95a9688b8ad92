#pragma once

#include "planners/a2c/a2c_params.h"
#include "planners/network_planner.h"
#include "planners/nn/adam.h"

namespace farlab {

// Advantage actor-critic (Sec. IV-D, Eqs. 20-21), synchronous: several episodes are flown in
// lockstep (sim/lockstep_episodes.h) by sampling the policy network pi(a|s; theta); every n steps
// both networks learn from the batch, the actor along delta_t * grad log pi (Eq. 20) plus an
// entropy bonus and the critic V(s; omega) toward the n-step return (Eq. 21), delta_t being the
// n-step advantage R_t - V(s_t). Separate actor and critic networks, each with its own Adam and learning rate.
// Input: planners/network_input.h; rewards learnt from may be shaped (planners/shaping_potential.h).
// act() is the argmax of the policy over the allowed actions (ActionMask).
class A2cPlanner final : public NetworkPlanner {
 public:
  // `values` of a2c_parameters().
  A2cPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed);

  std::string_view name() const override { return "a2c"; }
  void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& saved) override;
  std::vector<std::string> extra_columns() const override {
    return {"actor_loss", "critic_loss", "entropy", "greedy_reward"};
  }

  const A2cParams& params() const { return params_; }

 private:
  const nn::Mlp& trained() const override { return actor_; }
  // The critic's V of each free cell.
  void cell_values(const nn::Matrix& observations, const nn::Matrix& scores, CellOverlay& overlay) const override;
  // One update from the rollout buffers (Eqs. 20-21) at entropy weight `entropy_weight`; sets the loss figures.
  void learn(float entropy_weight);

  A2cParams params_;
  nn::Mlp actor_, critic_;  // pi(a|s; theta), V(s; omega)
  nn::Adam actor_adam_, critic_adam_;

  // Rollout buffers, row t * environments + e, reused every update.
  nn::Matrix step_obs_, rollout_obs_, actor_grad_, critic_grad_;
  std::vector<Action> actions_;
  std::vector<float> rewards_, returns_;
  std::vector<std::uint8_t> dones_;
  std::vector<std::uint8_t> allowed_;  // the mask of each row's state
  nn::MlpWorkspace ws_step_, ws_bootstrap_, ws_actor_, ws_critic_;
  nn::Vector actor_gradient_, critic_gradient_;
  float actor_loss_ = 0, critic_loss_ = 0, entropy_ = 0;
};

}  // namespace farlab
