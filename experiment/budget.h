#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "planners/planner.h"

namespace farlab::experiment {

// Training budgets by planner, from --budget: `PLANNER=EPISODES` (qlearning=200000; for ga the
// count is generations) or `PLANNER=SECONDSs` (ddqn=60s), and `PLANNER:PRESET=...` for one
// preset only. Giving both an episode count and seconds (two flags) means whichever runs out
// first. A planner without a budget trains its preset's default.
class BudgetTable {
 public:
  // Adds one --budget value; throws std::invalid_argument naming it and the problem.
  void add(std::string_view text);
  // The budget of a planner's preset: the preset's own entry, else the planner's, else none.
  TrainingBudget of(std::string_view planner, std::string_view preset) const;
  // The planners (and "planner:preset" names) given budgets.
  std::vector<std::string> names() const;

 private:
  std::map<std::string, TrainingBudget, std::less<>> budgets_;
};

// "200000 episodes", "60 s", "200000 episodes or 60 s", "the preset's default".
std::string describe_budget(const TrainingBudget& budget);

}  // namespace farlab::experiment
