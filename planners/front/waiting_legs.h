#pragma once

#include <cstdint>
#include <vector>

#include "sim/field.h"

namespace farlab {

// Legs of a flight between the base and the PoIs a landing flight can reach (the route's
// nodes: 0 the base, k >= 1 candidate k - 1), given the candidates already visited: the fewest
// steps that enter no waiting PoI on the way, since entering one visits it (SPEC section 2) and
// makes it another flight. PoIs no landing flight can reach are always waiting.
class WaitingLegs {
 public:
  // `candidates`: the PoIs (by index) a landing flight can reach, at most 31.
  WaitingLegs(const Field& field, std::vector<int> candidates);

  int node_count() const { return static_cast<int>(cells_.size()); }
  int cell(int node) const { return cells_[node]; }
  // The fewest steps between two nodes ignoring PoIs: a lower bound of every leg.
  int free_steps(int from, int to) const { return free_[from][to]; }

  // out[to]: the steps of the shortest leg from node `from` to the base and to each candidate
  // outside `visited` (bit k: candidate k), passing over no such candidate and no other PoI; -1
  // where there is none, and for the visited candidates.
  void legs(std::uint32_t visited, int from, std::vector<int>& out) const;

  // The moves of a shortest such leg from node `from` to node `to`, appended to `actions`:
  // the first move in N, E, S, W order that keeps to a shortest leg. Precondition: one exists.
  void fly_leg(std::uint32_t visited, int from, int to, std::vector<Action>& actions) const;

 private:
  bool waiting(std::uint32_t visited, int cell) const {
    const int node = node_at_[cell];
    return node == -2 || (node >= 1 && !(visited >> (node - 1) & 1));
  }
  // Breadth-first steps into distance_ from `start` that never pass over a waiting PoI: one is
  // entered (a leg may end there) but not crossed. It stops once every node of `wanted` (bit:
  // node) is reached; 0: it covers the field.
  void waiting_distances(std::uint32_t visited, int start, std::uint64_t wanted) const;
  // Whether some free shortest leg from `from` to `to` crosses none of the candidates in
  // `waiting` (nor any PoI that is no candidate): then the leg is the free one. Remembered per
  // leg and per the waiting candidates that lie on its free shortest legs, which are few.
  bool free_leg_clear(int from, int to, std::uint32_t waiting) const;
  // The search behind it: forward over the cells of the free shortest legs only.
  bool search_free_leg(int from, int to, std::uint32_t waiting) const;

  const Field* field_;
  std::vector<int> cells_;                           // per node
  std::vector<int> node_at_;                         // per cell: the node, -2 for a PoI that is no node, else -1
  std::vector<std::vector<int>> grid_;               // grid_[node][cell]: free steps
  std::vector<std::vector<int>> free_;               // free_[from][to]
  std::vector<std::vector<std::uint32_t>> between_;  // the candidates on some free shortest leg, bit 31: another PoI
  mutable std::vector<std::vector<std::int8_t>> clear_;  // [from * nodes + to][waiting subset]: -1 unknown
  mutable std::vector<int> distance_, queue_;
  mutable std::vector<int> reached_, frontier_;  // search_free_leg's own, apart from legs()'s distance_
};

}  // namespace farlab
