#include "planners/planner.h"

#include <fmt/format.h>

#include <stdexcept>

#include "planners/training_run.h"

namespace farlab {

void Planner::check_saved(const nlohmann::json& saved) const {
  if (!saved.is_object() || saved.value("planner", "") != name())
    throw std::invalid_argument(fmt::format("{}: not a saved {} planner", name(), name()));
  PlannerValues as_saved = values_;
  as_saved.from_json(saved.at("parameters"));
  if (as_saved != values_)
    throw std::invalid_argument(fmt::format("{}: saved with other parameters than this planner's", name()));
}

void Planner::record_flight(const EpisodeRecord& flown, const TrainingRun& run, const ProgressCallback& progress) {
  TrainingRecord r;
  r.episode = run.horizon();
  r.steps = flown.metrics.steps;
  r.collisions = flown.metrics.collisions;
  r.reward = flown.metrics.reward;
  r.reward_parts = flown.metrics.reward_parts;
  r.visited = flown.final_state.visited_count;
  records_.push_back(r);
  run.report(progress, records_.back());
}

}  // namespace farlab
