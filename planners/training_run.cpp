#include "planners/training_run.h"

#include <utility>

namespace farlab {

TrainingRun::TrainingRun(const TrainingBudget& budget, int default_episodes, int done, std::stop_token stop)
    : budget_seconds_(budget.seconds),
      planned_(budget.episodes > 0 ? budget.episodes : default_episodes),
      horizon_(done + planned_),
      stop_(std::move(stop)),
      start_(Clock::now()) {}

bool TrainingRun::must_stop() const {
  return stop_.stop_requested() || (budget_seconds_ > 0 && seconds() >= budget_seconds_);
}

double TrainingRun::seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

void TrainingRun::report(const ProgressCallback& progress, const TrainingRecord& last) const {
  if (progress) progress({last.episode, horizon_, seconds(), &last});
}

}  // namespace farlab
