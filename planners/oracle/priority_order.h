#pragma once

#include <array>
#include <vector>

#include "sim/risk.h"

namespace farlab {

// Whether `order` takes a node of a lower class only once every node of the higher classes in
// first..end-1 is in it; `risk(node)` gives a node's class.
template <class RiskOf>
bool higher_classes_first(int first, int end, const std::vector<int>& order, const RiskOf& risk) {
  std::array<int, kRiskCount> left{};
  for (int node = first; node < end; ++node) ++left[static_cast<int>(risk(node))];
  for (int node : order) {
    const int r = static_cast<int>(risk(node));
    for (int higher = 0; higher < r; ++higher)
      if (left[higher] > 0) return false;
    --left[r];
  }
  return true;
}

}  // namespace farlab
