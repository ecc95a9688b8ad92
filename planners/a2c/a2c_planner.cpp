#include "planners/a2c/a2c_planner.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planners/a2c/masked_softmax.h"
#include "planners/episode_record.h"
#include "planners/nn/gradient_clipping.h"
#include "sim/observation.h"

namespace farlab {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNoReturn = -std::numeric_limits<double>::infinity();

std::vector<int> network_sizes(const Field& field, const A2cParams& p, int outputs) {
  std::vector<int> sizes{observation_size(field)};
  for (int i = 0; i < p.hidden_layers; ++i) sizes.push_back(p.hidden_units);
  sizes.push_back(outputs);
  return sizes;
}

void write_row(const Field& field, nn::Matrix& m, int row, const EpisodeState& s) {
  write_observation(field, s, std::span<float>(m.data() + row * m.cols(), static_cast<std::size_t>(m.cols())));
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

A2cPlanner::A2cPlanner(std::shared_ptr<const Field> field, std::uint64_t seed, std::string_view preset)
    : Planner(std::move(field), seed), rng_(seed), best_return_(kNoReturn) {
  if (preset == "paper") {
    // Eqs. 20-21 as written: the one-step TD error as the advantage, one episode at a time, no
    // entropy bonus or clipping; Table V's learning rate for both networks, Table III's discount.
    params_.episodes = 5000;  // the paper gives none; one update per step makes these slow
    params_.actor_learning_rate = 0.6;
    params_.critic_learning_rate = 0.6;
    params_.gamma = 0.97;
    params_.environments = 1;
    params_.n_steps = 1;
    params_.entropy_coef = 0;
    params_.gradient_clip = 0;
    params_.mask_actions = false;
    params_.keep_best = false;
  }
  A2cParams& p = params_;
  parameters_.add("episodes", "training episodes when the budget names none", p.episodes, 1, 100000000);
  parameters_.add("hidden_layers", "hidden ReLU layers of each network", p.hidden_layers, 1, 8);
  parameters_.add("hidden_units", "width of each hidden layer", p.hidden_units, 1, 4096);
  parameters_.add("actor_learning_rate", "beta of Eq. 20: the policy network's Adam step", p.actor_learning_rate, 0,
                  10);
  parameters_.add("critic_learning_rate", "alpha of Eq. 21: the value network's Adam step", p.critic_learning_rate, 0,
                  10);
  parameters_.add("gamma", "discount factor", p.gamma, 0, 1);
  parameters_.add("environments", "episodes flown in lockstep", p.environments, 1, 1024);
  parameters_.add("n_steps", "steps per environment per update (n-step returns)", p.n_steps, 1, 1000);
  parameters_.add("entropy_coef", "weight of the entropy bonus", p.entropy_coef, 0, 100);
  parameters_.add("gradient_clip", "cap on each network's gradient norm; 0: none", p.gradient_clip, 0, 1e9);
  parameters_.add("mask_actions", "choose only moves that stay in the field off fire and obstacles, L on the base",
                  p.mask_actions);
  parameters_.add("eval_interval", "episodes between greedy evaluations (keep_best)", p.eval_interval, 1, 1000000);
  parameters_.add("keep_best", "act with the policy whose greedy episode earned the most", p.keep_best);
  rebuild();
}

void A2cPlanner::rebuild() {
  rng_ = Rng(seed_);
  mask_ = std::make_unique<ActionMask>(field(), params_.mask_actions);
  actor_ = nn::Mlp(network_sizes(field(), params_, kActionCount));
  critic_ = nn::Mlp(network_sizes(field(), params_, 1));
  // Small last layers: a near-uniform first policy and values near 0.
  actor_.initialize(rng_, 0.01f);
  critic_.initialize(rng_, 0.01f);
  actor_adam_ = nn::Adam(actor_.parameter_count(), {.learning_rate = static_cast<float>(params_.actor_learning_rate)});
  critic_adam_ =
      nn::Adam(critic_.parameter_count(), {.learning_rate = static_cast<float>(params_.critic_learning_rate)});
  policy_ = actor_;
  best_return_ = kNoReturn;
  episodes_done_ = 0;
  steps_ = 0;
  const int d = observation_size(field()), envs = params_.environments, batch = envs * params_.n_steps;
  step_obs_.resize(envs, d);
  rollout_obs_.resize(batch, d);
  one_obs_.resize(1, d);
  actor_grad_.resize(batch, kActionCount);
  critic_grad_.resize(batch, 1);
  actions_.assign(batch, Action::Land);
  rewards_.assign(batch, 0);
  returns_.assign(batch, 0);
  dones_.assign(batch, 0);
  cells_.assign(batch, 0);
}

void A2cPlanner::learn() {
  const int batch = static_cast<int>(actions_.size());
  const auto scale = 1.0f / static_cast<float>(batch);
  const float c = static_cast<float>(params_.entropy_coef);
  const nn::Matrix& logits = actor_.forward(rollout_obs_, ws_actor_);
  const nn::Matrix& value = critic_.forward(rollout_obs_, ws_critic_);
  actor_grad_.setZero();
  float actor_loss = 0, critic_loss = 0, entropy = 0;
  for (int i = 0; i < batch; ++i) {
    const std::uint8_t allowed = mask_->bits(cells_[i]);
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

double A2cPlanner::evaluate_greedy() {
  EpisodeState s = start_episode(field());
  double total = 0;
  while (!s.done()) {
    write_row(field(), one_obs_, 0, s);
    const Action a = best_allowed(actor_.forward(one_obs_, ws_one_).data(), mask_->bits(s.cell));
    total += step(field(), s, a).reward;
  }
  if (params_.keep_best && total >= best_return_) {
    best_return_ = total;
    policy_ = actor_;
  }
  return total;
}

void A2cPlanner::train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const auto must_stop = [&] { return stop.stop_requested() || (budget.seconds > 0 && elapsed() >= budget.seconds); };
  if (!started_) rebuild();  // parameters set since construction take effect
  started_ = true;
  actor_adam_.settings().learning_rate = static_cast<float>(params_.actor_learning_rate);
  critic_adam_.settings().learning_rate = static_cast<float>(params_.critic_learning_rate);

  const int envs = params_.environments, n = params_.n_steps;
  const int horizon = episodes_done_ + (budget.episodes > 0 ? budget.episodes : params_.episodes);
  std::vector<EpisodeState> states(envs, start_episode(field()));
  std::vector<TrainingRecord> running(envs);
  int trained = 0;
  bool evaluated_last = false;
  while (episodes_done_ < horizon) {
    bool cut = false;
    for (int t = 0; t < n && !cut; ++t) {
      if (must_stop()) {
        cut = true;  // the unfinished rollout is not learnt from, unfinished episodes leave no record
        break;
      }
      for (int e = 0; e < envs; ++e) write_row(field(), step_obs_, e, states[e]);
      const nn::Matrix& logits = actor_.forward(step_obs_, ws_step_);
      rollout_obs_.middleRows(t * envs, envs) = step_obs_;
      for (int e = 0; e < envs; ++e) {
        const int i = t * envs + e;
        EpisodeState& s = states[e];
        const std::uint8_t allowed = mask_->bits(s.cell);
        const Action a = sample(MaskedSoftmax(logits.data() + e * kActionCount, allowed), allowed, rng_);
        cells_[i] = s.cell;
        actions_[i] = a;
        const StepResult r = step(field(), s, a);
        ++steps_;
        rewards_[i] = static_cast<float>(r.reward);
        dones_[i] = r.done();
        record_step(running[e], r);
        if (!r.done()) continue;
        if (episodes_done_ < horizon) {  // episodes past the budget in the last rollout are not counted
          TrainingRecord& rec = running[e];
          rec.episode = ++episodes_done_;
          rec.visited = s.visited_count;
          double greedy = kNaN;
          evaluated_last = params_.keep_best && rec.episode % params_.eval_interval == 0;
          if (evaluated_last) greedy = evaluate_greedy();
          rec.extra = {actor_loss_, critic_loss_, entropy_, greedy};
          records_.push_back(std::move(rec));
          ++trained;
          if (progress) progress({episodes_done_, horizon, elapsed(), &records_.back()});
        }
        running[e] = TrainingRecord{};
        s = start_episode(field());
        if (stop.stop_requested()) {  // asked for after this episode: no more records from this step
          cut = true;
          break;
        }
      }
    }
    if (cut) break;
    // Bootstrap from V(s_{t+n}) where the episode goes on; a finished one contributes nothing.
    for (int e = 0; e < envs; ++e) write_row(field(), step_obs_, e, states[e]);
    const nn::Matrix& bootstrap = critic_.forward(step_obs_, ws_bootstrap_);
    const auto gamma = static_cast<float>(params_.gamma);
    for (int e = 0; e < envs; ++e) {
      float ret = bootstrap(e, 0);
      for (int t = n - 1; t >= 0; --t) {
        const int i = t * envs + e;
        ret = rewards_[i] + (dones_[i] ? 0.0f : gamma * ret);
        returns_[i] = ret;
      }
    }
    learn();
  }
  if (trained > 0) {
    if (!params_.keep_best)
      policy_ = actor_;
    else if (!evaluated_last)
      evaluate_greedy();
  }
}

Action A2cPlanner::act(const EpisodeState& state) const {
  nn::Matrix obs(1, observation_size(field()));
  write_row(field(), obs, 0, state);
  nn::MlpWorkspace ws;
  return best_allowed(policy_.forward(obs, ws).data(), mask_->bits(state.cell));
}

Inspection A2cPlanner::inspect(const EpisodeState& state) const {
  const Field& f = field();
  const int cells = f.cell_count();
  nn::Matrix obs(cells, observation_size(f));
  for (int cell = 0; cell < cells; ++cell) {
    EpisodeState there = state;
    there.cell = cell;
    write_row(f, obs, cell, there);
  }
  nn::MlpWorkspace ws_policy, ws_value;
  const nn::Matrix& logits = policy_.forward(obs, ws_policy);
  const nn::Matrix& value = critic_.forward(obs, ws_value);
  Inspection out;
  out.greedy.resize(cells);
  out.value.assign(cells, kNaN);
  for (int cell = 0; cell < cells; ++cell) {
    if (f.blocked(cell)) continue;
    out.greedy[cell] = best_allowed(logits.data() + cell * kActionCount, mask_->bits(cell));
    out.value[cell] = value(cell, 0);
  }
  return out;
}

nlohmann::json A2cPlanner::save() const {
  return {{"planner", "a2c"},
          {"parameters", parameters_.to_json()},
          {"episodes", episodes_done_},
          {"steps", steps_},
          {"best_return", std::isfinite(best_return_) ? nlohmann::json(best_return_) : nlohmann::json()},
          {"actor", actor_.to_json()},
          {"critic", critic_.to_json()},
          {"policy", policy_.to_json()},
          {"actor_adam", actor_adam_.to_json()},
          {"critic_adam", critic_adam_.to_json()}};
}

void A2cPlanner::load(const nlohmann::json& saved) {
  if (!saved.is_object() || saved.value("planner", "") != "a2c") throw std::invalid_argument("a2c: not a saved a2c");
  parameters_.from_json(saved.at("parameters"));
  rebuild();
  nn::Mlp actor = nn::Mlp::from_json(saved.at("actor"), "a2c.actor");
  nn::Mlp critic = nn::Mlp::from_json(saved.at("critic"), "a2c.critic");
  nn::Mlp policy = nn::Mlp::from_json(saved.at("policy"), "a2c.policy");
  if (actor.sizes() != actor_.sizes() || policy.sizes() != actor_.sizes() || critic.sizes() != critic_.sizes())
    throw std::invalid_argument("a2c: the saved networks do not fit this field and these parameters");
  actor_ = std::move(actor);
  critic_ = std::move(critic);
  policy_ = std::move(policy);
  actor_adam_.load_json(saved.at("actor_adam"), "a2c.actor_adam");
  critic_adam_.load_json(saved.at("critic_adam"), "a2c.critic_adam");
  const nlohmann::json& best = saved.at("best_return");
  best_return_ = best.is_number() ? best.get<double>() : kNoReturn;
  episodes_done_ = saved.at("episodes").get<int>();
  steps_ = saved.at("steps").get<long>();
  records_.clear();
  started_ = true;
}

}  // namespace farlab
