#include "planners/ddqn/ddqn_planner.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "planners/episode_record.h"
#include "planners/training_run.h"

namespace farlab {

DdqnPlanner::DdqnPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed)
    : NetworkPlanner(std::move(field), values, seed),
      params_(ddqn_parameters().params(values_)),
      learner_(input_, mask_, params_, rng_),
      n_step_(params_.n_steps, params_.gamma) {
  policy_ = learner_.online();
}

Action DdqnPlanner::explore_or_exploit(const Field& world, const EpisodeState& state, double epsilon) {
  if (rng_.uniform() < epsilon) return random_allowed_action(mask_.bits(Present(world, state)), rng_);
  std::array<float, kActionCount> q;
  learner_.q_values(world, state, q);
  return learner_.best_action(world, state, q.data());
}

void DdqnPlanner::train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) {
  const TrainingRun run(budget, params_.episodes, episodes_done_, std::move(stop));
  const int horizon = run.horizon();  // the schedules span every episode so far and this budget
  int trained = 0;
  bool evaluated_last = false;
  for (int e = episodes_done_; e < horizon && !run.must_stop(); ++e) {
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
    const std::shared_ptr<const Field> world = training_fires_.of_episode(static_cast<std::uint64_t>(e));
    EpisodeState s = start_episode(*world);
    double phi = potential(Present(*world, s));
    while (!s.done()) {
      if (run.must_stop()) {
        cut = true;  // an unfinished episode leaves no record; its transitions stay in memory
        n_step_.clear();
        break;
      }
      const EpisodeState before = s;
      const Action a = explore_or_exploit(*world, s, epsilon);
      const StepResult r = step(*world, s, a);
      record_step(rec, r);
      const double phi_next = potential(Present(*world, s));
      const double learnt = weights_.of(r) + params_.gamma * phi_next - phi;  // shaping: F = gamma Phi(s') - Phi(s)
      phi = phi_next;
      n_step_.push(world, before, a, learnt, s, r.done(), [&](const Transition& t) { learner_.remember(t); });
      ++steps_;
      if (learner_.memory_size() >= params_.learn_start && steps_ % params_.train_every == 0) {
        loss_sum += learner_.update(beta, rng_);
        ++updates;
      }
      if (params_.target_update_steps > 0 && steps_ % params_.target_update_steps == 0) learner_.sync_target();
    }
    if (cut) break;
    if (params_.target_update_steps == 0) learner_.sync_target();  // Algorithm 2 line 21, per episode
    rec.visited = s.visited_count;
    double greedy = kNoValue;
    evaluated_last = evaluates_after(e + 1);
    if (evaluated_last) greedy = evaluate_greedy();
    rec.extra = {updates > 0 ? loss_sum / updates : kNoValue, greedy};
    records_.push_back(std::move(rec));
    ++episodes_done_;
    ++trained;
    run.report(progress, records_.back());
  }
  finish_training(trained, evaluated_last);
}

void DdqnPlanner::cell_values(const nn::Matrix&, const nn::Matrix& q, CellOverlay& overlay) const {
  for (int cell = 0; cell < field().cell_count(); ++cell)
    if (overlay.greedy[cell]) overlay.value[cell] = q(cell, static_cast<int>(*overlay.greedy[cell]));
}

nlohmann::json DdqnPlanner::save() const {
  return save_with({{"online", learner_.online().to_json()},
                    {"target", learner_.target().to_json()},
                    {"adam", learner_.optimizer().to_json()}});
}

void DdqnPlanner::load(const nlohmann::json& saved) {
  load_shared(saved);
  nn::Mlp online = nn::Mlp::from_json(saved.at("online"), "ddqn.online");
  nn::Mlp target = nn::Mlp::from_json(saved.at("target"), "ddqn.target");
  if (online.sizes() != learner_.online().sizes() || target.sizes() != learner_.online().sizes())
    throw std::invalid_argument("ddqn: the saved networks do not fit this field and these parameters");
  learner_.online() = std::move(online);
  learner_.target() = std::move(target);
  learner_.optimizer().load_json(saved.at("adam"), "ddqn.adam");
}

}  // namespace farlab
