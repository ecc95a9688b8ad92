#include "experiment/front_cache.h"

#include <fmt/format.h>

namespace farlab::experiment {

namespace {

std::shared_ptr<const FieldFront> compute_front(const Field& field) {
  if (field.dynamic() || static_cast<int>(front_candidates(field).size()) > kMaxFrontPois) return nullptr;
  return std::make_shared<const FieldFront>(field_front(field));
}

}  // namespace

std::shared_ptr<const FieldFront> FrontCache::of(const JobSpec& job, const Field& field) {
  // The field, whoever flies it: the job's identity without its planner.
  const JobIdentity& id = job.id;
  const std::string key = fmt::format("{} {}-{}-{} {} seed {}", id.preset, id.configuration.pois,
                                      id.configuration.fires, id.configuration.obstacles, id.scenario_file, id.seed);
  std::promise<std::shared_ptr<const FieldFront>> promise;
  std::shared_future<std::shared_ptr<const FieldFront>> front;
  bool first = false;
  {
    const std::lock_guard lock(mutex_);
    const auto [it, inserted] = fronts_.try_emplace(key);
    if (inserted) it->second = promise.get_future().share();
    front = it->second;
    first = inserted;
  }
  if (first) {
    try {
      promise.set_value(compute_front(field));
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }
  return front.get();
}

FrontPlace front_place(const FieldFront& front, const EpisodeRecord& flight) {
  const FlightPlacement p = place_flight(front.front, front.space, front.volume, objective_point(flight));
  return {p.standing == FrontStanding::OnFront, p.hypervolume_ratio};
}

}  // namespace farlab::experiment
