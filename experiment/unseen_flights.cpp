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

GreedyFlight fly_greedy(const Planner& planner, const Field& world, bool fleet) {
  if (fleet) {
    const FleetRecord flight = greedy_fleet_episode(planner, world);
    return {flight.metrics.fleet, static_cast<int>(flight.shielded.size())};
  }
  const EpisodeRecord flight = greedy_episode(planner, world);
  return {flight.metrics, static_cast<int>(flight.shielded.size())};
}

UnseenFlights fly_unseen(const Planner& planner, int count, bool fleet) {
  const Field& field = planner.field();
  std::vector<Metrics> flights;
  int overrides = 0;
  for (int k = 1; k <= count; ++k) {
    const GreedyFlight flight = fly_greedy(planner, fire_realisation(field, unseen_fire_seed(field, k)), fleet);
    flights.push_back(flight.metrics);
    overrides += flight.shield_overrides;
  }
  UnseenFlights u = unseen_flights(flights);
  u.shield_overrides = overrides;
  return u;
}

}  // namespace farlab::experiment
