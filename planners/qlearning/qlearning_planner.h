#pragma once

#include <memory>

#include "planners/flight_paths.h"
#include "planners/planner.h"
#include "planners/qlearning/q_table.h"
#include "sim/random.h"

namespace farlab {

// The knobs of tabular Q-learning (Algorithm 1, Table III).
struct QLearningParams {
  double learning_rate = 0.001;  // alpha of Eq. 15
  double discount = 0.97;        // gamma of Eq. 15
  double epsilon_start = 1.0;    // Eq. 1
  double epsilon_min = 0.001;
  double epsilon_decay = 0.9996;  // per episode
  int episodes = 20000;           // the default budget
  double optimism = 0;            // a new state's Q starts at optimism * 2 (k + 1): landing (Eq. 11) with one PoI more
  double guide = 0;               // minus guide * steps to the nearest unvisited PoI (or home) where an action leads
  bool mask_useless = false;      // never fly out of the field, into fire or obstacles, or L off the base
  bool backward_replay = false;   // after each episode, apply Eq. 15 again from its last step to its first
  double homing = 0;         // per exploring step, the chance to fly straight home and land for the rest of the episode
  bool replay_best = false;  // after each episode, also replay the best episode so far backwards
};

// The paper's method: tabular Q-learning over (UAV cell, visited PoIs) on one field,
// epsilon-greedy with per-episode decay (Eq. 1), Bellman update of Eq. 15.
class QLearningPlanner final : public Planner {
 public:
  QLearningPlanner(std::shared_ptr<const Field> field, std::uint64_t seed, std::string_view preset);

  std::string_view name() const override { return "qlearning"; }
  void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) override;
  Action act(const EpisodeState& state) const override;
  Inspection inspect(const EpisodeState& state) const override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& saved) override;
  std::vector<std::string> extra_columns() const override { return {"states"}; }

  const QTable& table() const { return table_; }
  // Bellman updates (Eq. 15) made so far, replays included.
  long updates() const { return updates_; }
  double epsilon() const { return epsilon_; }

  static std::vector<std::string> presets() { return {"tuned", "paper"}; }
  static QLearningParams preset(std::string_view name);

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
  std::vector<std::array<bool, kActionCount>> allowed_;  // per cell, with mask_useless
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
