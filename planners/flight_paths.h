#pragma once

#include <vector>

#include "sim/episode.h"

namespace farlab {

// Shortest flight paths from every PoI cell and the base, for steering toward any of them.
class FlightPaths {
 public:
  explicit FlightPaths(const Field& field);

  // Steps from `cell` to PoI `poi` (or to the base for poi == -1); -1 if unreachable.
  int steps(int cell, int poi) const { return to_[poi + 1][cell]; }
  // A first move of a shortest path from `cell` to `poi` (-1: the base), preferring moves that
  // do not visit a PoI `avoid` marks. Precondition: reachable and not there yet.
  Action toward(int cell, int poi, const std::vector<bool>& avoid) const;

 private:
  const Field* field_;
  std::vector<std::vector<int>> to_;  // [poi + 1][cell]
};

}  // namespace farlab
