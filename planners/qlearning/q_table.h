#pragma once

#include <absl/container/flat_hash_map.h>

#include <array>
#include <cstdint>
#include <vector>

#include "sim/episode.h"

namespace farlab {

// The tabular learner's state (SPEC section 4): the UAV's cell and the set of visited PoIs, and
// on a dynamic field the fire tick (with a fixed realisation the fire, and so the PoIs lost,
// follow from it: the problem is Markov again up to the step within a tick).
struct QState {
  PoiSet visited;
  std::int32_t cell = 0;
  std::int32_t tick = 0;  // the fire tick, or with QLearningParams::time_bucket the steps' bucket

  friend bool operator==(const QState&, const QState&) = default;
  template <typename H>
  friend H AbslHashValue(H h, const QState& s) {
    return H::combine(std::move(h), s.cell, s.tick, s.visited.words());
  }
};

using QRow = std::array<double, kActionCount>;

// Q(s, a) for the states met so far: an open-addressing hash map from state to a row index,
// rows in one flat array so a row stays put while the map grows. Beside each row, the row each
// action led to, for learners whose transitions are fixed (a static field) to skip the map.
class QTable {
 public:
  // The row of a state, added with the values `initial(state)` gives if new.
  template <typename Initial>
  int row(const QState& state, Initial&& initial) {
    auto [it, fresh] = index_.try_emplace(state, static_cast<int>(rows_.size()));
    if (fresh) {
      rows_.push_back(initial(state));
      states_.push_back(state);
      successors_.push_back(kUnknownSuccessors);
    }
    return it->second;
  }
  // The row of a known state, or -1.
  int find(const QState& state) const {
    auto it = index_.find(state);
    return it == index_.end() ? -1 : it->second;
  }
  QRow& values(int row) { return rows_[row]; }
  const QRow& values(int row) const { return rows_[row]; }
  const QState& state(int row) const { return states_[row]; }
  // The row action `a` last led to from `row` as remembered by set_successor, or -1.
  int successor(int row, Action a) const { return successors_[row][static_cast<int>(a)]; }
  void set_successor(int row, Action a, int next) { successors_[row][static_cast<int>(a)] = next; }
  int size() const { return static_cast<int>(rows_.size()); }
  void clear() {
    index_.clear();
    rows_.clear();
    states_.clear();
    successors_.clear();
  }

 private:
  absl::flat_hash_map<QState, int> index_;
  std::vector<QRow> rows_;
  std::vector<QState> states_;
  static constexpr std::array<std::int32_t, kActionCount> kUnknownSuccessors{-1, -1, -1, -1, -1};
  std::vector<std::array<std::int32_t, kActionCount>> successors_;
};

}  // namespace farlab
