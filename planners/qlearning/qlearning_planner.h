#pragma once

#include <memory>
#include <span>

#include "planners/action_mask.h"
#include "planners/flight_paths.h"
#include "planners/nearest_poi_flight.h"
#include "planners/planner.h"
#include "planners/qlearning/q_table.h"
#include "planners/qlearning/qlearning_params.h"
#include "planners/training_fires.h"
#include "sim/random.h"

namespace farlab {

// The paper's method: tabular Q-learning over (UAV cell, visited PoIs) on one field, and the
// fire tick on a dynamic one, epsilon-greedy with per-episode decay (Eq. 1), Bellman update of Eq. 15.
// With polish, on a static field, the best flight is improved after training (route_polish.h) and
// act flies it wherever the state is the flight's at that step, resumes it where it can
// (planned_flight.h) and, off it on a static field, flies NearestPoiFlight; the table elsewhere.
class QLearningPlanner final : public Planner {
 public:
  // `values` of qlearning_parameters().
  QLearningPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed);

  std::string_view name() const override { return "qlearning"; }
  void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) override;
  Action act(const Present& present) const override;
  // Keeps out of `world`'s fire, and meets its states as states of `world`.
  CellOverlay inspect(const EpisodeState& state) const override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& saved) override;
  std::vector<std::string> extra_columns() const override { return {"states"}; }

  const QTable& table() const { return table_; }
  // Bellman updates (Eq. 15) made so far, replays included.
  long updates() const { return updates_; }
  double epsilon() const { return epsilon_; }
  // Training episodes behind the table, those of the files it was loaded from included.
  long episodes_trained() const { return episodes_loaded_ + static_cast<long>(records_.size()); }
  // With polish: the flight act flies (empty without).
  const std::vector<Action>& flight() const { return flight_; }
  const QLearningParams& params() const { return params_; }

 private:
  struct Transition {
    int row;
    Action action;
    double reward;
    int next_row;               // -1 after the last step
    std::uint8_t allowed_next;  // the actions allowed after the step
  };

  // The state of the table an episode state is.
  QState key(const EpisodeState& s) const {
    return {s.visited, s.cell, time_in_state_ ? s.tick : params_.time_bucket > 0 ? s.steps / params_.time_bucket : 0};
  }
  // The actions allowed in the present with the UAV on `cell`.
  std::uint8_t allowed(const Present& now, int cell) const {
    return fire_mask_ ? mask_.bits(now, cell) : mask_.bits(cell);
  }
  std::uint8_t allowed(const Present& now) const { return allowed(now, now.state().cell); }
  // The greedy action of a row among the allowed actions, and its value.
  static std::pair<Action, double> best(const QRow& q, std::uint8_t allowed) {
    const Action a = best_allowed(q.data(), allowed);
    return {a, q[static_cast<int>(a)]};
  }
  void update(int row, Action a, double reward, int next_row, std::uint8_t allowed_next);
  // Q of the present's actions when first met (see QLearningParams::optimism and guide); `state`
  // is the present's key.
  QRow initial_row(const QState& state, const Present& now) const;

  QLearningParams params_;
  QTable table_;
  FlightPaths paths_;
  NearestPoiFlight off_plan_;
  ActionMask mask_;     // with mask_useless
  bool time_in_state_;  // the fire tick
  bool fire_mask_;      // the mask also keeps out of the fire of the moment
  TrainingFires training_fires_;
  Rng rng_;
  double epsilon_;
  // Eq. 15 applied from the last transition to the first.
  void replay_backwards(const std::vector<Transition>& transitions);
  // The better of the best training episode and the greedy flight, improved, replayed through
  // Eq. 15 and kept as the flight act flies.
  void polish();
  // The transitions of a flight of the field, with the rows of states not met before added.
  std::vector<Transition> transitions_of(std::span<const Action> flight);
  void adopt_flight(std::vector<Action> flight);

  std::vector<Transition> episode_;
  std::vector<Transition> best_episode_;
  double best_return_ = -std::numeric_limits<double>::infinity();
  long updates_ = 0;
  std::vector<bool> avoid_none_;
  std::vector<Action> flight_;               // with polish
  std::vector<EpisodeState> flight_states_;  // before each of its actions
  long episodes_loaded_ = 0;
};

}  // namespace farlab
