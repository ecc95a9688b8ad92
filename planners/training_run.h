#pragma once

#include <chrono>
#include <stop_token>

#include "planners/planner.h"

namespace farlab {

// One call of Planner::train(), the same for every planner: the episode it trains to and when it
// must stop. Episodes are counted over the planner's life: a call after `done` episodes (or
// generations) plans the budget's episodes, or the preset's `default_episodes` when the budget
// gives none, and ends at horizon() unless stopped first, by hand or by the time budget. Either
// stop makes where training ended depend on the machine (planners/machine_dependence.h).
class TrainingRun {
 public:
  TrainingRun(const TrainingBudget& budget, int default_episodes, int done, std::stop_token stop);

  // The episodes this call plans.
  int planned() const { return planned_; }
  // The episode count at which this call's training ends: done + planned.
  int horizon() const { return horizon_; }
  // A stop asked for by hand, or the time budget spent.
  bool must_stop() const;
  bool stop_requested() const { return stop_.stop_requested(); }
  // Seconds since the call began.
  double seconds() const;
  // Reports episode `last` (its TrainingRecord::episode) to `progress`, if there is one.
  void report(const ProgressCallback& progress, const TrainingRecord& last) const;

 private:
  using Clock = std::chrono::steady_clock;

  double budget_seconds_;
  int planned_;
  int horizon_;
  std::stop_token stop_;
  Clock::time_point start_;
};

}  // namespace farlab
