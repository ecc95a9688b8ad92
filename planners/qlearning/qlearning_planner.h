#pragma once

#include <memory>

#include "planners/action_mask.h"
#include "planners/flight_paths.h"
#include "planners/planner.h"
#include "planners/qlearning/q_table.h"
#include "planners/qlearning/qlearning_params.h"
#include "sim/random.h"

namespace farlab {

// The paper's method: tabular Q-learning over (UAV cell, visited PoIs) on one field,
// epsilon-greedy with per-episode decay (Eq. 1), Bellman update of Eq. 15.
class QLearningPlanner final : public Planner {
 public:
  // `values` of qlearning_parameters().
  QLearningPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed);

  std::string_view name() const override { return "qlearning"; }
  void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) override;
  Action act(const EpisodeState& state) const override;
  CellOverlay inspect(const EpisodeState& state) const override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& saved) override;
  std::vector<std::string> extra_columns() const override { return {"states"}; }

  const QTable& table() const { return table_; }
  // Bellman updates (Eq. 15) made so far, replays included.
  long updates() const { return updates_; }
  double epsilon() const { return epsilon_; }
  const QLearningParams& params() const { return params_; }

 private:
  struct Transition {
    int row;
    Action action;
    double reward;
    int next_row;  // -1 after the last step
  };

  // The greedy action of a row among the allowed actions at a cell, and its value.
  std::pair<Action, double> best(const QRow& q, int cell) const;
  void update(int row, Action a, double reward, int next_row, int cell_after);
  // Q of a state's actions when first met (see QLearningParams::optimism and guide).
  QRow initial_row(const QState& state) const;

  QLearningParams params_;
  QTable table_;
  FlightPaths paths_;
  ActionMask mask_;  // with mask_useless
  Rng rng_;
  double epsilon_;
  // Eq. 15 applied from the last transition to the first.
  void replay_backwards(const std::vector<Transition>& transitions);

  std::vector<Transition> episode_;
  std::vector<Transition> best_episode_;
  double best_return_ = -std::numeric_limits<double>::infinity();
  long updates_ = 0;
  std::vector<bool> avoid_none_;
};

}  // namespace farlab
