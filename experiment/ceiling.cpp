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

Ceiling fly_ceiling(const Field& field, int count, const PlannerRegistry& registry, std::uint64_t seed) {
  const PlannerInfo& oracle = registry.at(kCeilingPlanner);
  const PlannerValues values = job_values(registry, kCeilingPlanner, oracle.presets.front().name);
  std::vector<Metrics> flights;
  bool exact = true;
  for (int k = 1; k <= count; ++k) {
    const auto world = std::make_shared<const Field>(fire_realisation(field, unseen_fire_seed(field, k)));
    const std::unique_ptr<Planner> planner = registry.make(world, values, seed);
    // The oracle plans in one go, whatever the budget; nothing to stop.
    planner->train({}, {}, {});
    flights.push_back(greedy_episode(*planner).metrics);
    exact = exact && planner->summary().value("exact", false);
  }
  return {unseen_flights(flights), exact};
}

Ceiling CeilingCache::of(const JobSpec& job, const Field& field, const PlannerRegistry& registry) {
  // The field, whoever flies it: the job's identity without its planner.
  const JobIdentity& id = job.id;
  const std::string key =
      fmt::format("{} {}-{}-{} {} seed {} unseen {}", id.preset, id.configuration.pois, id.configuration.fires,
                  id.configuration.obstacles, id.scenario_file, id.seed, job.unseen);
  std::promise<Ceiling> promise;
  std::shared_future<Ceiling> ceiling;
  bool first = false;
  {
    const std::lock_guard lock(mutex_);
    const auto [it, inserted] = ceilings_.try_emplace(key);
    if (inserted) it->second = promise.get_future().share();
    ceiling = it->second;
    first = inserted;
  }
  if (first) {
    try {
      promise.set_value(fly_ceiling(field, job.unseen, registry, id.seed));
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }
  return ceiling.get();
}

}  // namespace farlab::experiment
