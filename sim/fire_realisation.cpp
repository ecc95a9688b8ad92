#include "sim/fire_realisation.h"

#include "sim/fire_random.h"

namespace farlab {

Field fire_realisation(const Field& field, std::uint64_t fire_seed) {
  Scenario other = field.scenario();
  other.dynamics->seed = fire_seed;
  return Field(std::move(other));
}

std::uint64_t training_fire_seed(std::uint64_t planner_seed, std::uint64_t episode) {
  // The constant keeps this stream apart from the fire's own u(seed, k, c).
  return mix(mix(planner_seed ^ 0x747261696E696E67u) ^ episode);
}

}  // namespace farlab
