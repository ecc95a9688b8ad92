#include "planners/ddqn/ddqn_planner.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planners/episode_record.h"
#include "sim/observation.h"

namespace farlab {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNoReturn = -std::numeric_limits<double>::infinity();
}  // namespace

DdqnPlanner::DdqnPlanner(std::shared_ptr<const Field> field, std::uint64_t seed, std::string_view preset)
    : Planner(std::move(field), seed), rng_(seed), best_return_(kNoReturn) {
  if (preset == "paper") {
    // Table V; what it does not give: Table III's discount, the squared loss of Eq. 18,
    // no masking, no clipping, and the final network (no snapshot selection).
    params_.episodes = 300;  // the paper gives none; at batch 512 every step, 300 already take minutes
    params_.learning_rate = 0.6;
    params_.batch_size = 512;
    params_.learn_start = 512;
    params_.memory_capacity = 5000;
    params_.gamma = 0.97;
    params_.huber_delta = 0;
    params_.gradient_clip = 0;
    params_.mask_actions = false;
    params_.keep_best = false;
  }
  DdqnParams& p = params_;
  parameters_.add("episodes", "training episodes when the budget names none", p.episodes, 1, 100000000);
  parameters_.add("hidden_layers", "hidden ReLU layers of the Q-network", p.hidden_layers, 1, 8);
  parameters_.add("hidden_units", "width of each hidden layer", p.hidden_units, 1, 4096);
  parameters_.add("learning_rate", "Adam step size (Table V: 0.6, which diverges)", p.learning_rate, 0, 10);
  parameters_.add("gamma", "discount factor of Eq. 19", p.gamma, 0, 1);
  parameters_.add("memory_capacity", "replay memory size (Table V: 5000)", p.memory_capacity, 1, 2000000);
  parameters_.add("batch_size", "transitions per gradient step (Table V: 512)", p.batch_size, 1, 65536);
  parameters_.add("learn_start", "transitions stored before the first gradient step", p.learn_start, 1, 2000000);
  parameters_.add("train_every", "environment steps per gradient step", p.train_every, 1, 1000000);
  parameters_.add("target_update_steps", "0: copy Q to Q' after every episode (Table V); K: every K steps",
                  p.target_update_steps, 0, 100000000);
  parameters_.add("epsilon_start", "initial exploration rate (Table V: 1)", p.epsilon_start, 0, 1);
  parameters_.add("epsilon_min", "minimum exploration rate (Table V: 0.005)", p.epsilon_min, 0, 1);
  parameters_.add("epsilon_decay", "linear epsilon decay over this fraction of the training episodes", p.epsilon_decay,
                  0, 1);
  parameters_.add("per_alpha", "prioritisation exponent of Eq. 17 (0: uniform replay)", p.per_alpha, 0, 10);
  parameters_.add("per_beta", "importance-sampling exponent at the start, annealed to 1", p.per_beta, 0, 1);
  parameters_.add("per_epsilon", "added to |TD error| in Eq. 16", p.per_epsilon, 1e-12, 1e6);
  parameters_.add("huber_delta", "Huber loss threshold; 0: the squared loss of Eq. 18", p.huber_delta, 0, 1e6);
  parameters_.add("gradient_clip", "cap on the gradient's global norm; 0: none", p.gradient_clip, 0, 1e9);
  parameters_.add("mask_actions", "choose only moves that stay in the field off fire and obstacles, L on the base",
                  p.mask_actions);
  parameters_.add("eval_interval", "episodes between greedy evaluations (keep_best)", p.eval_interval, 1, 1000000);
  parameters_.add("keep_best", "act with the network whose greedy episode earned the most", p.keep_best);
  rebuild();
}

void DdqnPlanner::rebuild() {
  rng_ = Rng(seed_);
  mask_ = std::make_unique<ActionMask>(field(), params_.mask_actions);
  learner_ = std::make_unique<DoubleQLearner>(field(), *mask_, params_, rng_);
  policy_ = learner_->online();
  best_return_ = kNoReturn;
  total_steps_ = 0;
  episodes_done_ = 0;
}

Action DdqnPlanner::explore_or_exploit(const EpisodeState& state, double epsilon) {
  if (rng_.uniform() < epsilon) return random_allowed_action(*mask_, state.cell, rng_);
  std::array<float, kActionCount> q;
  learner_->q_values(state, q);
  return learner_->best_action(state.cell, q.data());
}

double DdqnPlanner::evaluate_greedy() {
  EpisodeState s = start_episode(field());
  double total = 0;
  std::array<float, kActionCount> q;
  while (!s.done()) {
    learner_->q_values(s, q);
    total += step(field(), s, learner_->best_action(s.cell, q.data())).reward;
  }
  if (params_.keep_best && total >= best_return_) {
    best_return_ = total;
    policy_ = learner_->online();
  }
  return total;
}

void DdqnPlanner::train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const auto must_stop = [&] { return stop.stop_requested() || (budget.seconds > 0 && elapsed() >= budget.seconds); };
  if (!started_) rebuild();  // parameters set since construction take effect
  started_ = true;
  learner_->optimizer().settings().learning_rate = static_cast<float>(params_.learning_rate);

  const int first = episodes_done_;
  const int planned = budget.episodes > 0 ? budget.episodes : params_.episodes;
  const int horizon = first + planned;  // the schedules span every episode so far and this budget
  int trained = 0;
  bool evaluated_last = false;
  for (int e = first; e < horizon && !must_stop(); ++e) {
    const double decay_span = params_.epsilon_decay * horizon;
    const double progress_in_decay = decay_span > 0 ? std::min(1.0, e / decay_span) : 1.0;
    const double epsilon =
        params_.epsilon_start + (params_.epsilon_min - params_.epsilon_start) * progress_in_decay;  // linear, Table V
    const double beta = params_.per_beta + (1.0 - params_.per_beta) * std::min(1.0, (e + 1.0) / horizon);

    TrainingRecord rec;
    rec.episode = e + 1;
    rec.epsilon = epsilon;
    double loss_sum = 0;
    int updates = 0;
    bool cut = false;
    EpisodeState s = start_episode(field());
    while (!s.done()) {
      if (must_stop()) {
        cut = true;  // an unfinished episode leaves no record; its transitions stay in memory
        break;
      }
      const EpisodeState before = s;
      const Action a = explore_or_exploit(s, epsilon);
      const StepResult r = step(field(), s, a);
      record_step(rec, r);
      learner_->remember({before, s, a, static_cast<float>(r.reward), r.done()});
      ++total_steps_;
      if (learner_->memory_size() >= params_.learn_start && total_steps_ % params_.train_every == 0) {
        loss_sum += learner_->update(beta, rng_);
        ++updates;
      }
      if (params_.target_update_steps > 0 && total_steps_ % params_.target_update_steps == 0) learner_->sync_target();
    }
    if (cut) break;
    if (params_.target_update_steps == 0) learner_->sync_target();  // Algorithm 2 line 21, per episode
    rec.visited = s.visited_count;
    double greedy = kNaN;
    evaluated_last = params_.keep_best && (e + 1) % params_.eval_interval == 0;
    if (evaluated_last) greedy = evaluate_greedy();
    rec.extra = {updates > 0 ? loss_sum / updates : kNaN, greedy};
    records_.push_back(std::move(rec));
    ++episodes_done_;
    ++trained;
    if (progress) progress({e + 1, horizon, elapsed(), &records_.back()});
  }
  if (trained > 0) {
    if (!params_.keep_best)
      policy_ = learner_->online();
    else if (!evaluated_last)
      evaluate_greedy();
  }
}

Action DdqnPlanner::act(const EpisodeState& state) const {
  nn::Matrix obs(1, observation_size(field()));
  write_observation(field(), state, std::span<float>(obs.data(), static_cast<std::size_t>(obs.cols())));
  nn::MlpWorkspace ws;
  return learner_->best_action(state.cell, policy_.forward(obs, ws).data());
}

Inspection DdqnPlanner::inspect(const EpisodeState& state) const {
  const Field& f = field();
  const int n = f.cell_count();
  nn::Matrix obs(n, observation_size(f));
  for (int cell = 0; cell < n; ++cell) {
    EpisodeState there = state;
    there.cell = cell;
    write_observation(f, there, std::span<float>(obs.data() + cell * obs.cols(), static_cast<std::size_t>(obs.cols())));
  }
  nn::MlpWorkspace ws;
  const nn::Matrix& q = policy_.forward(obs, ws);
  Inspection out;
  out.greedy.resize(n);
  out.value.assign(n, kNaN);
  for (int cell = 0; cell < n; ++cell) {
    if (f.blocked(cell)) continue;
    const Action a = learner_->best_action(cell, q.data() + cell * kActionCount);
    out.greedy[cell] = a;
    out.value[cell] = q(cell, static_cast<int>(a));
  }
  return out;
}

nlohmann::json DdqnPlanner::save() const {
  return {{"planner", "ddqn"},
          {"parameters", parameters_.to_json()},
          {"episodes", episodes_done_},
          {"steps", total_steps_},
          {"best_return", std::isfinite(best_return_) ? nlohmann::json(best_return_) : nlohmann::json()},
          {"online", learner_->online().to_json()},
          {"target", learner_->target().to_json()},
          {"policy", policy_.to_json()},
          {"adam", learner_->optimizer().to_json()}};
}

void DdqnPlanner::load(const nlohmann::json& saved) {
  if (!saved.is_object() || saved.value("planner", "") != "ddqn") throw std::invalid_argument("ddqn: not a saved ddqn");
  parameters_.from_json(saved.at("parameters"));
  rebuild();
  const std::vector<int> sizes = q_network_sizes(field(), params_.hidden_layers, params_.hidden_units);
  nn::Mlp online = nn::Mlp::from_json(saved.at("online"), "ddqn.online");
  nn::Mlp target = nn::Mlp::from_json(saved.at("target"), "ddqn.target");
  nn::Mlp policy = nn::Mlp::from_json(saved.at("policy"), "ddqn.policy");
  if (online.sizes() != sizes || target.sizes() != sizes || policy.sizes() != sizes)
    throw std::invalid_argument("ddqn: the saved networks do not fit this field and these parameters");
  learner_->online() = std::move(online);
  learner_->target() = std::move(target);
  policy_ = std::move(policy);
  learner_->optimizer().load_json(saved.at("adam"), "ddqn.adam");
  total_steps_ = saved.at("steps").get<long>();
  const nlohmann::json& best = saved.at("best_return");
  best_return_ = best.is_number() ? best.get<double>() : kNoReturn;
  // Records are not saved; resumed schedules count from the saved episode total.
  episodes_done_ = saved.at("episodes").get<int>();
  records_.clear();
  started_ = true;
}

}  // namespace farlab
