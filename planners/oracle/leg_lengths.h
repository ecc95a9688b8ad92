#pragma once

#include <cstdint>
#include <vector>

#include "planners/oracle/route_problem.h"

namespace farlab {

// The flight steps of a leg between two nodes of a RouteProblem that visits no PoI on the way
// but those already visited (one it crossed would be visited then, out of the route's order): the
// shortest path where the PoIs still waiting, but the leg's end, are closed. Such a path crosses
// visited PoIs only, and between two of them it crosses none, so its length is the shortest way
// through the visited PoIs by hops that cross no PoI at all. For most legs that is the distance,
// whatever is visited; only where every shortest path crosses a PoI does it depend on the
// visited set, and then only on the PoIs within the detour, each combination of which is worked
// out once, when first asked. Bit k of a visited set is node k + 1.
class LegLengths {
 public:
  explicit LegLengths(const RouteProblem& problem);

  // Steps from node `a` to node `b` with the PoIs `visited(bit)` says crossable (a's own among
  // them); -1 if every way crosses a waiting PoI.
  template <class Visited>
  int steps(const Visited& visited, int a, int b) {
    const int at = detour_[static_cast<std::size_t>(a) * nodes_ + b];
    if (at < 0) return problem_.distance[a][b];
    Detour& detour = detours_[at];
    std::uint32_t key = 0;
    through_.clear();
    const bool kept = !detour.steps.empty();  // then at most 16 bits
    for (std::size_t i = 0; i < detour.bits.size(); ++i)
      if (visited(detour.bits[i])) {
        if (kept) key |= std::uint32_t{1} << i;
        through_.push_back(detour.bits[i] + 1);
      }
    if (!kept) return hops(a, b);
    std::int16_t& steps = detour.steps[key];
    if (steps == kUnknown) steps = static_cast<std::int16_t>(hops(a, b));
    return steps;
  }
  // Bit k of a set of PoI nodes (node k + 1), as steps() asks.
  static auto in(std::uint32_t mask) {
    return [mask](int bit) { return (mask >> bit & 1u) != 0; };
  }

  // The moves of the flight from the base through `order` (PoI nodes) and home, each leg by
  // steps(); -1 if a leg has no way.
  int length(const std::vector<int>& order);

 private:
  static constexpr std::int16_t kUnknown = -2;
  // A leg whose shortest paths all cross another PoI: the PoIs (bits) within its detour, and
  // its steps for each combination of them visited (bit i of the key: bits[i]; kUnknown until
  // asked), when there are few enough to keep.
  struct Detour {
    std::vector<int> bits;
    std::vector<std::int16_t> steps;
  };
  // The shortest way from `a` to `b` by hops that cross no PoI, through the nodes of through_.
  int hops(int a, int b);

  const RouteProblem& problem_;
  int nodes_ = 0;
  std::vector<std::vector<int>> clear_;  // [a][b]: steps of a path that crosses no PoI, or -1
  std::vector<int> detour_;              // [a * nodes + b]: index into detours_, or -1
  std::vector<Detour> detours_;
  std::vector<int> through_;  // steps()' nodes passed through, for hops()
  std::vector<int> dist_;     // hops()' own
  std::vector<bool> done_;
};

}  // namespace farlab
