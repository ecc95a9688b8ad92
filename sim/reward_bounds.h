#pragma once

#include <array>

#include "sim/field.h"

namespace farlab {

// The least and the most one step can earn in each reward part (Eq. 10's end, poi, col, pow, in
// RewardPart's order) on a field: the bounds of a vector reward's space. A step earns in exactly
// one part, so every part's range holds 0.
struct RewardBounds {
  std::array<double, 4> low{};
  std::array<double, 4> high{};
};

RewardBounds reward_bounds(const FieldDefinition& field);

}  // namespace farlab
