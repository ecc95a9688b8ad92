#include "planners/a2c/a2c_planner.h"

#include <algorithm>
#include <span>
#include <stdexcept>
#include <utility>

#include "planners/a2c/masked_softmax.h"
#include "planners/episode_record.h"
#include "planners/nn/gradient_clipping.h"
#include "planners/training_run.h"
#include "sim/lockstep_episodes.h"

namespace farlab {

namespace {

std::vector<int> network_sizes(const NetworkInput& input, const A2cParams& p, int outputs) {
  std::vector<int> sizes{input.size()};
  for (int i = 0; i < p.hidden_layers; ++i) sizes.push_back(p.hidden_units);
  sizes.push_back(outputs);
  return sizes;
}

// Draws an action from the masked policy with one Rng draw.
Action sample(const MaskedSoftmax& pi, std::uint8_t allowed, Rng& rng) {
  const auto u = static_cast<float>(rng.uniform());
  float cumulative = 0;
  int last = 0;
  for (int a = 0; a < kActionCount; ++a) {
    if (!((allowed >> a) & 1u)) continue;
    cumulative += pi.probability[a];
    last = a;
    if (u < cumulative) return static_cast<Action>(a);
  }
  return static_cast<Action>(last);  // u beyond a sum rounded below 1
}

}  // namespace

A2cPlanner::A2cPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed)
    : NetworkPlanner(std::move(field), values, seed),
      params_(a2c_parameters().params(values_)),
      actor_(network_sizes(input_, params_, kActionCount)),
      critic_(network_sizes(input_, params_, 1)) {
  // Small last layers: a near-uniform first policy and values near 0.
  actor_.initialize(rng_, 0.01f);
  critic_.initialize(rng_, 0.01f);
  actor_adam_ = nn::Adam(actor_.parameter_count(), {.learning_rate = static_cast<float>(params_.actor_learning_rate)});
  critic_adam_ =
      nn::Adam(critic_.parameter_count(), {.learning_rate = static_cast<float>(params_.critic_learning_rate)});
  policy_ = actor_;
  const int d = input_.size(), envs = params_.environments, batch = envs * params_.n_steps;
  step_obs_.resize(envs, d);
  rollout_obs_.resize(batch, d);
  actor_grad_.resize(batch, kActionCount);
  critic_grad_.resize(batch, 1);
  actions_.assign(batch, Action::Land);
  rewards_.assign(batch, 0);
  returns_.assign(batch, 0);
  dones_.assign(batch, 0);
  allowed_.assign(batch, 0);
}

void A2cPlanner::learn(float entropy_weight) {
  const int batch = static_cast<int>(actions_.size());
  const auto scale = 1.0f / static_cast<float>(batch);
  const float c = entropy_weight;
  const nn::Matrix& logits = actor_.forward(rollout_obs_, ws_actor_);
  const nn::Matrix& value = critic_.forward(rollout_obs_, ws_critic_);
  actor_grad_.setZero();
  float actor_loss = 0, critic_loss = 0, entropy = 0;
  for (int i = 0; i < batch; ++i) {
    const std::uint8_t allowed = allowed_[i];
    const MaskedSoftmax pi(logits.data() + i * kActionCount, allowed);
    const float advantage = returns_[i] - value(i, 0);  // delta_t, n-step
    const int taken = static_cast<int>(actions_[i]);
    for (int a = 0; a < kActionCount; ++a) {
      if (!((allowed >> a) & 1u)) continue;
      // Eq. 20: d(-A log pi(a_t))/dz_a = -A (1[a = a_t] - pi_a); the entropy bonus -c H adds
      // c pi_a (log pi_a + H).
      actor_grad_(i, a) = scale * (-advantage * ((a == taken ? 1.0f : 0.0f) - pi.probability[a]) +
                                   c * pi.probability[a] * (pi.log_probability[a] + pi.entropy));
    }
    critic_grad_(i, 0) = -scale * advantage;  // Eq. 21: V moves along delta_t * grad V
    actor_loss -= pi.log_probability[taken] * advantage;
    critic_loss += 0.5f * advantage * advantage;
    entropy += pi.entropy;
  }
  actor_.backward(ws_actor_, actor_grad_, actor_gradient_);
  critic_.backward(ws_critic_, critic_grad_, critic_gradient_);
  nn::clip_gradient_norm(actor_gradient_, static_cast<float>(params_.gradient_clip));
  nn::clip_gradient_norm(critic_gradient_, static_cast<float>(params_.gradient_clip));
  actor_adam_.step(actor_.parameters(), actor_gradient_);
  critic_adam_.step(critic_.parameters(), critic_gradient_);
  actor_loss_ = actor_loss * scale;
  critic_loss_ = critic_loss * scale;
  entropy_ = entropy * scale;
}

void A2cPlanner::train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) {
  const TrainingRun run(budget, params_.episodes, episodes_done_, std::move(stop));
  const int envs = params_.environments, n = params_.n_steps;
  const int horizon = run.horizon();
  // The stepper numbers episodes as they start, from 0: fresh_fire gives each its own realisation.
  LockstepEpisodes episodes(envs, [this, first = episodes_done_](std::uint64_t k) {
    return training_fires_.of_episode(static_cast<std::uint64_t>(first) + k);
  });
  std::vector<double> potentials(envs);
  for (int e = 0; e < envs; ++e) potentials[e] = potential(episodes.present(e));
  std::vector<TrainingRecord> running(envs);
  const auto gamma = static_cast<float>(params_.gamma);
  int trained = 0;
  bool evaluated_last = false;
  while (episodes_done_ < horizon) {
    bool cut = false;
    for (int t = 0; t < n && !cut; ++t) {
      if (run.must_stop()) {
        cut = true;  // the unfinished rollout is not learnt from, unfinished episodes leave no record
        break;
      }
      for (int e = 0; e < envs; ++e) write_input(episodes.present(e), step_obs_, e);
      const nn::Matrix& logits = actor_.forward(step_obs_, ws_step_);
      rollout_obs_.middleRows(t * envs, envs) = step_obs_;
      for (int e = 0; e < envs; ++e) {
        const int i = t * envs + e;
        const std::uint8_t allowed = mask_.bits(episodes.present(e));
        allowed_[i] = allowed;
        actions_[i] = sample(MaskedSoftmax(logits.data() + e * kActionCount, allowed), allowed, rng_);
      }
      episodes.step(std::span<const Action>(actions_).subspan(static_cast<std::size_t>(t * envs),
                                                              static_cast<std::size_t>(envs)));
      for (int e = 0; e < envs; ++e) {
        const int i = t * envs + e;
        const StepResult& r = episodes.last(e);
        const Present after = r.done() ? episodes.ended_present(e) : episodes.present(e);
        ++steps_;
        const double phi = potential(after);  // shaping: F = gamma Phi(s') - Phi(s)
        rewards_[i] = static_cast<float>(weights_.of(r) + gamma * phi - potentials[e]);
        potentials[e] = phi;
        dones_[i] = r.done();
        record_step(running[e], r);
        if (!r.done()) continue;
        if (episodes_done_ < horizon) {  // episodes past the budget in the last rollout are not counted
          TrainingRecord& rec = running[e];
          rec.episode = ++episodes_done_;
          rec.visited = after.state().visited_count;
          double greedy = kNoValue;
          evaluated_last = evaluates_after(rec.episode);
          if (evaluated_last) greedy = evaluate_greedy();
          rec.extra = {actor_loss_, critic_loss_, entropy_, greedy};
          records_.push_back(std::move(rec));
          ++trained;
          run.report(progress, records_.back());
        }
        running[e] = TrainingRecord{};
        // The stepper started the next episode in its place.
        potentials[e] = potential(episodes.present(e));
        if (run.stop_requested()) {  // asked for after this episode: no more records from this step
          cut = true;
          break;
        }
      }
    }
    if (cut) break;
    // Bootstrap from V(s_{t+n}) where the episode goes on; a finished one contributes nothing.
    for (int e = 0; e < envs; ++e) write_input(episodes.present(e), step_obs_, e);
    const nn::Matrix& bootstrap = critic_.forward(step_obs_, ws_bootstrap_);
    for (int e = 0; e < envs; ++e) {
      float ret = bootstrap(e, 0);
      for (int t = n - 1; t >= 0; --t) {
        const int i = t * envs + e;
        ret = rewards_[i] + (dones_[i] ? 0.0f : gamma * ret);
        returns_[i] = ret;
      }
    }
    const double done = std::min(1.0, static_cast<double>(episodes_done_) / horizon);
    learn(static_cast<float>(params_.entropy_coef + (params_.entropy_final - params_.entropy_coef) * done));
  }
  finish_training(trained, evaluated_last);
}

void A2cPlanner::cell_values(const nn::Matrix& observations, const nn::Matrix&, CellOverlay& overlay) const {
  nn::MlpWorkspace ws;
  const nn::Matrix& value = critic_.forward(observations, ws);
  for (int cell = 0; cell < field().cell_count(); ++cell)
    if (overlay.greedy[cell]) overlay.value[cell] = value(cell, 0);
}

nlohmann::json A2cPlanner::save() const {
  return save_with({{"actor", actor_.to_json()},
                    {"critic", critic_.to_json()},
                    {"actor_adam", actor_adam_.to_json()},
                    {"critic_adam", critic_adam_.to_json()}});
}

void A2cPlanner::load(const nlohmann::json& saved) {
  load_shared(saved);
  nn::Mlp actor = nn::Mlp::from_json(saved.at("actor"), "a2c.actor");
  nn::Mlp critic = nn::Mlp::from_json(saved.at("critic"), "a2c.critic");
  if (actor.sizes() != actor_.sizes() || critic.sizes() != critic_.sizes())
    throw std::invalid_argument("a2c: the saved networks do not fit this field and these parameters");
  actor_ = std::move(actor);
  critic_ = std::move(critic);
  actor_adam_.load_json(saved.at("actor_adam"), "a2c.actor_adam");
  critic_adam_.load_json(saved.at("critic_adam"), "a2c.critic_adam");
}

}  // namespace farlab
