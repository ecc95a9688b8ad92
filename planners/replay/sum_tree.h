#pragma once

#include <span>
#include <vector>

namespace farlab {

// Non-negative priorities of `capacity` slots in a complete binary tree whose inner nodes hold
// the sum (and the minimum) of their subtree: setting a priority and finding the slot at a
// prefix sum are O(log capacity), which is what proportional prioritized replay needs.
// Each update recomputes the path from the leaf as left + right, never adding a difference,
// so the sums never drift: they are always the tree-order sums of the current priorities.
class SumTree {
 public:
  explicit SumTree(int capacity);

  int capacity() const { return capacity_; }
  // Sets a slot's priority (>= 0, finite). Precondition: 0 <= slot < capacity().
  void set(int slot, double priority);
  double get(int slot) const { return sum_[leaves_ + slot]; }
  // The sum of every priority.
  double total() const { return sum_[1]; }
  // The smallest positive priority (infinity when none is positive).
  double min() const { return min_[1]; }

  // The slot whose interval [prefix of the slots before it, that + its priority) holds `value`.
  // Values outside [0, total()) are clamped, and a slot of priority 0 is never returned while
  // total() > 0. Precondition: total() > 0.
  int find(double value) const;
  // find() of each value into `slots` (values are consumed), a tree level at a time for all of
  // them, so that their memory loads overlap instead of waiting for one another.
  void find(std::span<double> values, std::span<int> slots) const;

  // The sum stored in tree node `node` (1 is the root, 2n and 2n + 1 its children): for tests.
  double node_sum(int node) const { return sum_[node]; }
  int node_count() const { return 2 * leaves_; }
  int first_leaf() const { return leaves_; }

 private:
  // One step of find() from an inner node: the child holding `value`, made relative to it.
  int child(int node, double& value) const {
    const int left = 2 * node;
    // Rounding can leave `value` at or just past a subtree's sum; never step into an empty one.
    if ((value < sum_[left] && sum_[left] > 0) || sum_[left + 1] <= 0) return left;
    value -= sum_[left];
    return left + 1;
  }

  int capacity_;
  int leaves_;  // a power of two >= capacity; leaves past capacity stay 0
  std::vector<double> sum_;
  std::vector<double> min_;
};

}  // namespace farlab
