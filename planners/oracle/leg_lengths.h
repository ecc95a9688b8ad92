#pragma once

#include <cstdint>
#include <vector>

#include "planners/oracle/route_problem.h"

namespace farlab {

// The flight steps of a leg between two nodes of a RouteProblem that visits no PoI on the way
// but those already visited (one it crossed would be visited then, out of the route's order):
// the shortest path where the PoIs still waiting, but the leg's end, are closed. For most legs
// that is the distance, whatever is visited; only where every shortest path crosses a PoI does
// it depend on the visited set, and then only on the PoIs that lie within the detour, whose
// every combination is searched once up front. Bit k of a visited set is node k + 1; exact
// searches only (at most kMaxExactPois candidates).
class LegLengths {
 public:
  explicit LegLengths(const RouteProblem& problem);

  // Steps from node `a` to node `b` with the PoIs of `visited` crossable (a's own among them);
  // -1 if every way crosses a waiting PoI.
  int steps(std::uint32_t visited, int a, int b) const {
    const int at = detour_[a * nodes_ + b];
    if (at < 0) return problem_.distance[a][b];
    const Detour& d = detours_[at];
    std::uint32_t key = 0;
    for (std::size_t i = 0; i < d.bits.size(); ++i) key |= (visited >> d.bits[i] & 1u) << i;
    return d.steps[key];
  }

  // Whether some leg had more PoIs within its detour than are searched: those legs may take
  // longer than the shortest way through the visited PoIs (never shorter than it flies).
  bool approximate() const { return approximate_; }

 private:
  // A leg whose shortest paths all cross another PoI: the PoIs (bits) that lie within its
  // detour, and its steps for each combination of them visited (bit i of the key: bits[i]).
  struct Detour {
    std::vector<int> bits;
    std::vector<int> steps;
  };

  const RouteProblem& problem_;
  int nodes_ = 0;
  std::vector<int> detour_;  // [a * nodes + b]: index into detours_, or -1
  std::vector<Detour> detours_;
  bool approximate_ = false;
};

}  // namespace farlab
