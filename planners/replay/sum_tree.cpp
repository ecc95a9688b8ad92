#include "planners/replay/sum_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace farlab {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

SumTree::SumTree(int capacity) : capacity_(capacity), leaves_(1) {
  if (capacity < 1) throw std::invalid_argument("SumTree: capacity must be at least 1");
  while (leaves_ < capacity) leaves_ *= 2;
  sum_.assign(2 * leaves_, 0.0);
  min_.assign(2 * leaves_, kInfinity);
}

void SumTree::set(int slot, double priority) {
  if (slot < 0 || slot >= capacity_) throw std::out_of_range("SumTree::set: slot outside the tree");
  if (!(priority >= 0) || !std::isfinite(priority))
    throw std::invalid_argument("SumTree::set: priority must be finite and non-negative");
  int node = leaves_ + slot;
  sum_[node] = priority;
  min_[node] = priority > 0 ? priority : kInfinity;
  for (node /= 2; node >= 1; node /= 2) {
    sum_[node] = sum_[2 * node] + sum_[2 * node + 1];
    min_[node] = std::min(min_[2 * node], min_[2 * node + 1]);
  }
}

int SumTree::find(double value) const {
  value = std::clamp(value, 0.0, total());
  int node = 1;
  while (node < leaves_) {
    const int left = 2 * node;
    // Rounding can leave `value` at or just past a subtree's sum; never step into an empty one.
    if ((value < sum_[left] && sum_[left] > 0) || sum_[left + 1] <= 0) {
      node = left;
    } else {
      value -= sum_[left];
      node = left + 1;
    }
  }
  return node - leaves_;
}

}  // namespace farlab
