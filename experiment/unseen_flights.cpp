#include "experiment/unseen_flights.h"

#include <vector>

#include "sim/fire_realisation.h"

namespace farlab::experiment {

std::uint64_t unseen_fire_seed(const Field& field, int k) {
  return field.scenario().dynamics->seed + static_cast<std::uint64_t>(k);
}

UnseenFlights unseen_flights(std::span<const Metrics> flights) {
  UnseenFlights u{spread_of(flights), {}};
  for (const Metrics& m : flights) u.rescued.push_back(rescued_of(m));
  return u;
}

UnseenFlights fly_unseen(const Planner& planner, int count) {
  const Field& field = planner.field();
  std::vector<Metrics> flights;
  int overrides = 0;
  for (int k = 1; k <= count; ++k) {
    const EpisodeRecord flight = greedy_episode(planner, fire_realisation(field, unseen_fire_seed(field, k)));
    flights.push_back(flight.metrics);
    overrides += static_cast<int>(flight.shielded.size());
  }
  UnseenFlights u = unseen_flights(flights);
  u.shield_overrides = overrides;
  return u;
}

}  // namespace farlab::experiment
