#pragma once

#include <vector>

namespace farlab {

// An Or-opt move of a PoI order: the segment of `length` PoIs from `from` taken out and put back
// at position `at` of what is left (between rest[at - 1] and rest[at]), reversed or not.
inline std::vector<int> segment_moved(const std::vector<int>& order, int from, int length, int at, bool reversed) {
  std::vector<int> moved = order;
  moved.erase(moved.begin() + from, moved.begin() + from + length);
  if (reversed)
    moved.insert(moved.begin() + at, order.rend() - from - length, order.rend() - from);
  else
    moved.insert(moved.begin() + at, order.begin() + from, order.begin() + from + length);
  return moved;
}

}  // namespace farlab
