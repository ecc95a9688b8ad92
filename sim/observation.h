#pragma once

#include <span>

#include "sim/present.h"

namespace farlab {

// The planes function approximators see (SPEC section 4), each width x height in row-major
// order, then the battery fraction. They show the world of the moment: on a dynamic field the
// fire at the state's tick and the waiting PoIs where they stand, in their class of now.
// Obstacle holds the no-fly cells too.
enum class ObservationPlane { Fire, Obstacle, UnvisitedHigh, UnvisitedModerate, UnvisitedLow, Uav, Base };
inline constexpr int kObservationPlanes = 7;

// Floats in one observation of the field.
int observation_size(const FieldDefinition& field);

// Writes the observation of `state`; `out` must hold observation_size(field) floats.
void write_observation(const Present& now, std::span<float> out);

}  // namespace farlab
