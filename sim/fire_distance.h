#pragma once

#include <algorithm>
#include <climits>
#include <span>

namespace farlab {

// A squared distance to the fire where nothing burns.
inline constexpr long kNoFire = LONG_MAX;

// Squared distance between the centres of `cell` and the nearest of the `burning` cells, on a
// grid `width` cells wide (indices y * width + x), or kNoFire: what risk classes and fleeing
// PoIs measure, on the realisation's fire or a forecast member's.
inline long fire_distance2(int width, int cell, std::span<const int> burning) {
  const int x = cell % width, y = cell / width;
  long best = kNoFire;
  for (const int c : burning) {
    const long dx = c % width - x, dy = c / width - y;
    best = std::min(best, dx * dx + dy * dy);
  }
  return best;
}

}  // namespace farlab
