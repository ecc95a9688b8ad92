#pragma once

#include <cstdint>

#include "sim/field.h"

namespace farlab {

// The same field with the fire of another seed (SPEC section 7: scenario + dynamics.seed is one
// realisation). Precondition: field.dynamic().
Field fire_realisation(const Field& field, std::uint64_t fire_seed);

// The fire seed of training episode `episode` when a planner trains on a fresh fire every episode:
// counter-based on the planner's seed, so a run is reproducible, and apart from the seeds
// `evaluate --realisations` and the robustness table fly (the scenario's seed + 1, + 2, ...).
std::uint64_t training_fire_seed(std::uint64_t planner_seed, std::uint64_t episode);

}  // namespace farlab
