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
  while (node < leaves_) node = child(node, value);
  return node - leaves_;
}

void SumTree::find(std::span<double> values, std::span<int> slots) const {
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = std::clamp(values[i], 0.0, total());
    slots[i] = 1;
  }
  // Every leaf is at the same depth: as many steps down as the leaves take to halve to one.
  for (int level = leaves_; level > 1; level /= 2)
    for (std::size_t i = 0; i < values.size(); ++i) slots[i] = child(slots[i], values[i]);
  for (int& slot : slots) slot -= leaves_;
}

}  // namespace farlab
