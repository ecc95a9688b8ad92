#pragma once

#include <cstdint>
#include <span>

#include "experiment/result_record.h"
#include "planners/planner.h"

namespace farlab::experiment {

// The fire seed of a field's k-th unseen realisation (k from 1): the field's fire seed + k, the
// seeds `evaluate --realisations` flies. Precondition: field.dynamic().
std::uint64_t unseen_fire_seed(const Field& field, int k);

// The spread of flights' metrics and the PoIs each rescued, in order. Precondition: not empty.
UnseenFlights unseen_flights(std::span<const Metrics> flights);

// The planner's greedy policy flown closed-loop on its field's first `count` unseen realisations:
// its fleet episode (greedy_fleet_episode, SPEC section 10) with `fleet`, else its lone UAV's.
UnseenFlights fly_unseen(const Planner& planner, int count, bool fleet = false);

// The metrics and the shield's overrides of the planner's greedy flight on `world`: its fleet's
// with `fleet`, else its lone UAV's.
struct GreedyFlight {
  Metrics metrics;
  int shield_overrides = 0;
};
GreedyFlight fly_greedy(const Planner& planner, const Field& world, bool fleet);

}  // namespace farlab::experiment
