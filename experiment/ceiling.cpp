#include "experiment/ceiling.h"

#include <fmt/format.h>

#include <memory>
#include <vector>

#include "experiment/run_job.h"
#include "experiment/unseen_flights.h"
#include "sim/fire_realisation.h"

namespace farlab::experiment {

bool is_ceiling(const PlannerRegistry& registry, std::string_view planner, std::string_view preset) {
  const PlannerInfo* info = registry.find(kCeilingPlanner);
  return info && planner == kCeilingPlanner && preset == info->presets.front().name;
}

Ceiling fly_ceiling(const Field& field, int count, const PlannerRegistry& registry, std::uint64_t seed, bool fleet) {
  const PlannerInfo& oracle = registry.at(kCeilingPlanner);
  const PlannerValues values = job_values(registry, kCeilingPlanner, oracle.presets.front().name);
  std::vector<Metrics> flights;
  bool exact = true;
  for (int k = 1; k <= count; ++k) {
    const auto world = std::make_shared<const Field>(fire_realisation(field, unseen_fire_seed(field, k)));
    const std::unique_ptr<Planner> planner = registry.make(world, values, seed);
    // The oracle plans in one go, whatever the budget; nothing to stop.
    planner->train({}, {}, {});
    flights.push_back(fly_greedy(*planner, *world, fleet).metrics);
    exact = exact && field.fleet_size() == 1 && planner->summary().value("exact", false);
  }
  return {unseen_flights(flights), exact};
}

Ceiling CeilingCache::of(const JobSpec& job, const Field& field, const PlannerRegistry& registry) {
  return cache_.of(fmt::format("{} unseen {} fleet {}", field_key(job.id), job.unseen, job.id.fleet),
                   [&] { return fly_ceiling(field, job.unseen, registry, job.id.seed, job.id.fleet > 0); });
}

}  // namespace farlab::experiment
