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
  for (int k = 1; k <= count; ++k)
    flights.push_back(greedy_episode(planner, fire_realisation(field, unseen_fire_seed(field, k))).metrics);
  return unseen_flights(flights);
}

}  // namespace farlab::experiment
