#include "experiment/best_return.h"

#include <memory>

#include "experiment/ceiling.h"
#include "experiment/run_job.h"

namespace farlab::experiment {

BestReturn fly_best_return(const Field& field, const PlannerRegistry& registry, std::uint64_t seed) {
  const PlannerValues values = job_values(registry, kCeilingPlanner, kBestReturnPreset);
  const std::unique_ptr<Planner> planner = registry.make(std::make_shared<const Field>(field), values, seed);
  planner->train({}, {}, {});
  const Metrics m = greedy_episode(*planner).metrics;
  return {m.reward, m.energy, planner->summary().value("exact", false)};
}

}  // namespace farlab::experiment
