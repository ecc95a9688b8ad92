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

// The planner's greedy policy flown closed-loop on its field's first `count` unseen realisations.
UnseenFlights fly_unseen(const Planner& planner, int count);

}  // namespace farlab::experiment
