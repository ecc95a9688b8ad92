#include "planners/qlearning/qlearning_planner.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <utility>

#include "planners/flight_letters.h"
#include "planners/planned_flight.h"
#include "planners/qlearning/route_polish.h"
#include "planners/qlearning/table_memory.h"
#include "planners/training_run.h"

namespace farlab {

QLearningPlanner::QLearningPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed)
    : Planner(std::move(field), values, seed),
      params_(qlearning_parameters().params(values_)),
      paths_(*field_),
      off_plan_(*field_),
      mask_(*field_, params_.mask_useless),
      time_in_state_(field_->dynamic() && params_.fire_tick),
      fire_mask_(field_->dynamic() && params_.mask_useless),
      training_fires_(field_, seed, params_.fresh_fire, params_.fire_pool),
      rng_(seed),
      epsilon_(params_.epsilon_start) {
  avoid_none_.assign(this->field().poi_count(), false);
}

QRow QLearningPlanner::initial_row(const QState& s, const Present& now) const {
  const Field& f = field();
  // Steps from `cell` to the nearest PoI not in `visited`, or to landing when none is left:
  // a map-informed start (Q-value initialisation, Wiewiora 2003) that Eq. 15 then corrects.
  // PoIs lost to the fire by the state's tick count as gone (fleeing PoIs: where they started).
  PoiSet gone = s.visited;
  if (time_in_state_ && !f.flee()) gone = gone.plus(now.state().lost);
  const auto to_go = [&](int cell, const PoiSet& visited) {
    int nearest = -1;
    for (int k = 0; k < f.poi_count() && params_.guide != 0; ++k) {
      const int d = visited.contains(k) ? -1 : paths_.steps(cell, k);
      if (d >= 0 && (nearest < 0 || d < nearest)) nearest = d;
    }
    return nearest >= 0 ? nearest : paths_.steps(cell, -1) + 1;
  };
  // Optimism: every action looks as if it led to landing with one PoI more (Eq. 11), so what
  // has not been tried looks better than what has; landing itself is worth what it gives.
  const int k = s.visited.size(), left = f.poi_count() - gone.size();
  QRow q;
  for (Action a : kAllActions) {
    int visits = k + std::min(1, left), steps;
    if (a == Action::Land) {
      const bool landing = s.cell == f.base_index();
      if (landing) visits = k;
      steps = landing && left == 0 ? 0 : to_go(s.cell, gone) + 1;
    } else if (const int to = f.target(s.cell, a); to < 0 || f.blocked(to) || (time_in_state_ && now.burning(to))) {
      steps = to_go(s.cell, gone) + 1;
    } else {
      PoiSet after = gone;
      if (f.poi_at(to) >= 0) after.insert(f.poi_at(to));
      steps = 1 + to_go(to, after);
    }
    q[static_cast<int>(a)] = params_.optimism * 2.0 * visits - params_.guide * steps;
  }
  return q;
}

void QLearningPlanner::update(int row, Action a, double reward, int next_row, std::uint8_t allowed_next) {
  // Eq. 15; a last step has no successor to bootstrap from.
  const double future = next_row < 0 ? 0.0 : params_.discount * best(table_.values(next_row), allowed_next).second;
  ++updates_;
  double& q = table_.values(row)[static_cast<int>(a)];
  q += params_.learning_rate * (reward + future - q);
}

void QLearningPlanner::train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) {
  const Field& home = field();
  const TrainingRun run(budget, params_.episodes, static_cast<int>(records_.size()), std::move(stop));
  check_q_table_fits(home, run.planned(), time_in_state_ ? home.tick_every() : params_.time_bucket);
  const bool fixed_successors = !home.dynamic() && params_.time_bucket == 0;
  int start_row = -1;  // with fixed successors, every episode's first row
  // One allocation for the records instead of a doubling series, each of whose pages the kernel
  // must fault in afresh (a tenth of the loop's time on forest8); capped, since the window trains
  // with an endless budget and would otherwise ask for a hundred megabytes at every start.
  records_.reserve(records_.size() + static_cast<std::size_t>(std::min(run.planned(), 1 << 17)));
  for (int e = static_cast<int>(records_.size()); e < run.horizon() && !run.must_stop(); ++e) {
    const std::shared_ptr<const Field> fire = training_fires_.of_episode(static_cast<std::uint64_t>(e));
    const Field& f = *fire;
    EpisodeState s = start_episode(f);
    const Present now(f, s);
    const auto initial = [this, &now](const QState& q) { return initial_row(q, now); };
    int row = start_row >= 0 ? start_row : table_.row(key(s), initial);
    if (fixed_successors) start_row = row;
    std::uint8_t allowed_now = allowed(now);
    TrainingRecord record;
    double learnt_return = 0;  // under the reward weights, which replay_best compares
    record.episode = e + 1;
    record.epsilon = epsilon_;
    episode_.clear();
    bool homing = false;
    while (!s.done()) {
      Action a;
      // Q-learning is off-policy: flights home that the greedy policy would not take yet teach
      // it where turning back pays, which the battery (not part of the state) makes hard to find.
      if (!homing && params_.homing > 0 && rng_.uniform() < params_.homing) homing = true;
      if (homing) {
        a = s.cell == f.base_index() || paths_.steps(s.cell, -1) < 0 ? Action::Land
                                                                     : paths_.toward(s.cell, -1, avoid_none_);
        // The way home on the field's map may run into the fire of the moment: no flight home then.
        if (!((allowed_now >> static_cast<int>(a)) & 1u)) {
          homing = false;
          a = best(table_.values(row), allowed_now).first;
        }
      } else if (rng_.uniform() < epsilon_) {
        a = random_allowed_action(allowed_now, rng_);
      } else {
        a = best(table_.values(row), allowed_now).first;
      }
      const StepResult r = step(f, s, a);
      int next_row = -1;
      if (!r.done()) {
        // On a static field (cell, visited set) and the action fix the next state: its row is
        // remembered, which saves hashing it again.
        next_row = fixed_successors ? table_.successor(row, a) : -1;
        if (next_row < 0) {
          next_row = table_.row(key(s), initial);
          if (fixed_successors) table_.set_successor(row, a, next_row);
        }
      }
      allowed_now = allowed(now);
      const double learnt = params_.of(r);
      update(row, a, learnt, next_row, allowed_now);
      if (params_.backward_replay || params_.replay_best) episode_.push_back({row, a, learnt, next_row, allowed_now});
      learnt_return += learnt;
      record.reward += r.reward;
      record.reward_parts.add(r);
      row = next_row;
    }
    // Replaying the episode backwards carries a late reward to the first step in one sweep
    // instead of one step per episode.
    if (params_.backward_replay) replay_backwards(episode_);
    // The battery is not part of the state, so a state met later in another flight can
    // overwrite what the best flight taught; replaying the best flight keeps it (self-imitation).
    if (params_.replay_best) {
      if (learnt_return > best_return_) {
        best_return_ = learnt_return;
        best_episode_ = episode_;
      }
      replay_backwards(best_episode_);
    }
    record.steps = s.steps;
    record.collisions = s.collisions;
    record.visited = s.visited_count;
    record.extra = {static_cast<double>(table_.size())};
    records_.push_back(std::move(record));
    epsilon_ = std::max(params_.epsilon_min, epsilon_ * params_.epsilon_decay);  // Eq. 1
    run.report(progress, records_.back());
  }
  if (params_.polish && !home.dynamic()) polish();
}

void QLearningPlanner::polish() {
  flight_.clear();
  flight_states_.clear();
  const FlownFlight greedy = fly_flight(field(), greedy_actions(*this), params_);
  std::vector<Action> start = greedy.actions;
  if (!best_episode_.empty() && best_return_ > greedy.reward) {
    start.clear();
    for (const Transition& t : best_episode_) start.push_back(t.action);
  }
  Rng rng(seed_);
  FlownFlight polished =
      polish_flight(field(), paths_, start, {params_.polish_flights, params_.polish_restarts}, rng, params_);
  std::vector<Transition> flown = transitions_of(polished.actions);
  replay_backwards(flown);
  if (params_.replay_best) {
    best_return_ = polished.reward;
    best_episode_ = std::move(flown);
  }
  adopt_flight(std::move(polished.actions));
}

std::vector<QLearningPlanner::Transition> QLearningPlanner::transitions_of(std::span<const Action> flight) {
  const Field& f = field();
  std::vector<Transition> out;
  EpisodeState s = start_episode(f);
  const Present now(f, s);
  const auto initial = [this, &now](const QState& q) { return initial_row(q, now); };
  int row = table_.row(key(s), initial);
  for (Action a : flight) {
    const StepResult r = step(f, s, a);
    const int next_row = r.done() ? -1 : table_.row(key(s), initial);
    out.push_back({row, a, params_.of(r), next_row, allowed(now)});
    row = next_row;
  }
  return out;
}

void QLearningPlanner::adopt_flight(std::vector<Action> flight) {
  flight_ = std::move(flight);
  flight_states_.clear();
  EpisodeState s = start_episode(field());
  for (Action a : flight_) {
    flight_states_.push_back(s);
    step(field(), s, a);
  }
}

void QLearningPlanner::replay_backwards(const std::vector<Transition>& transitions) {
  for (auto t = transitions.rbegin(); t != transitions.rend(); ++t)
    update(t->row, t->action, t->reward, t->next_row, t->allowed_next);
}

Action QLearningPlanner::act(const Present& present) const {
  const EpisodeState& state = present.state();
  if (const auto planned = planned_action(flight_states_, flight_, state, [&] { return allowed(present); }))
    return *planned;
  // Off its polished flight a fleet's UAV meets sets of PoIs visited that training barely met,
  // where the table's greedy actions may point at each other (docs/fleets.md).
  if (!flight_.empty() && !field().dynamic()) return off_plan_.act(present);
  const QState k = key(state);
  const int row = table_.find(k);
  return best(row < 0 ? initial_row(k, present) : table_.values(row), allowed(present)).first;
}

CellOverlay QLearningPlanner::inspect(const EpisodeState& state) const {
  const Field& f = field();
  CellOverlay out;
  out.greedy.resize(f.cell_count());
  out.value.assign(f.cell_count(), std::numeric_limits<double>::quiet_NaN());
  for (int cell = 0; cell < f.cell_count(); ++cell) {
    EpisodeState there = state;
    there.cell = cell;
    const int row = table_.find(key(there));
    if (row < 0) continue;
    const auto [a, v] = best(table_.values(row), allowed(Present(f, state), cell));
    out.greedy[cell] = a;
    out.value[cell] = v;
  }
  return out;
}

nlohmann::json QLearningPlanner::save() const {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < table_.size(); ++r) {
    const QState& s = table_.state(r);
    nlohmann::json saved_row = {s.cell, s.visited.words(), table_.values(r)};
    if (time_in_state_ || params_.time_bucket > 0) saved_row.push_back(s.tick);
    rows.push_back(std::move(saved_row));
  }
  nlohmann::json saved = {{"planner", "qlearning"},
                          {"parameters", values_.to_json()},
                          {"epsilon", epsilon_},
                          {"episodes_trained", episodes_trained()},
                          {"q", std::move(rows)}};
  if (!flight_.empty()) saved["flight"] = flight_letters(flight_);
  return saved;
}

void QLearningPlanner::load(const nlohmann::json& saved) {
  check_saved(saved);
  epsilon_ = saved.at("epsilon").get<double>();
  episodes_loaded_ = saved.contains("episodes_trained") ? saved.at("episodes_trained").get<long>() : 0;
  records_.clear();
  table_.clear();
  for (const auto& r : saved.at("q")) {
    QState s;
    s.cell = r.at(0).get<int>();
    if (s.cell < 0 || s.cell >= field().cell_count())
      throw std::invalid_argument("qlearning: a saved cell is outside the field");
    const auto words = r.at(1).get<std::array<std::uint64_t, PoiSet::kWords>>();
    for (int w = 0; w < PoiSet::kWords; ++w)
      for (int b = 0; b < 64; ++b)
        if (words[w] >> b & 1) {
          if (w * 64 + b >= field().poi_count())
            throw std::invalid_argument(
                fmt::format("qlearning: a saved state has PoI {} visited, but the field has {} PoIs", w * 64 + b,
                            field().poi_count()));
          s.visited.insert(w * 64 + b);
        }
    if (time_in_state_ || params_.time_bucket > 0) s.tick = r.at(3).get<int>();
    table_.values(table_.row(s, [](const QState&) { return QRow{}; })) = r.at(2).get<QRow>();
  }
  flight_.clear();
  flight_states_.clear();
  if (saved.contains("flight")) {
    std::vector<Action> flight = flight_of(saved.at("flight"), "qlearning");
    // A flight that does not land here is another field's (the window carries a planner over
    // to a changed field): the table flies instead.
    if (const FlownFlight flown = fly_flight(field(), flight); flown.landed && flown.actions.size() == flight.size())
      adopt_flight(std::move(flight));
  }
}

}  // namespace farlab
