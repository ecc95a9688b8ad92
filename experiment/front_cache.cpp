#include "experiment/front_cache.h"

namespace farlab::experiment {

namespace {

std::shared_ptr<const FieldFront> compute_front(const Field& field) {
  if (field.dynamic() || static_cast<int>(front_candidates(field).size()) > kMaxFrontPois) return nullptr;
  return std::make_shared<const FieldFront>(field_front(field));
}

}  // namespace

std::shared_ptr<const FieldFront> FrontCache::of(const JobSpec& job, const Field& field) {
  return cache_.of(field_key(job.id), [&] { return compute_front(field); });
}

FrontPlace front_place(const FieldFront& front, const EpisodeRecord& flight) {
  const FlightPlacement p = place_flight(front.front, front.space, front.volume, objective_point(flight));
  return {p.standing == FrontStanding::OnFront, p.hypervolume_ratio};
}

}  // namespace farlab::experiment
