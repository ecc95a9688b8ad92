#pragma once

#include <cstdint>
#include <vector>

#include "planners/oracle/route_problem.h"

namespace farlab {

// The most candidates SubsetRoutes takes: its table holds 2^n * n entries.
inline constexpr int kMaxSubsetPois = 16;

// For every set of candidates, the fewest moves of a flight from the base through that set and
// home that lands (Held-Karp over (set, last PoI)), each leg the shortest path whatever it
// crosses: no fleet flight in which a UAV visits exactly that set flies it in fewer, so the
// sets' costs bound a fleet's flight from below. Bit k of a set is node k + 1.
// Precondition: problem.candidates.size() <= kMaxSubsetPois.
class SubsetRoutes {
 public:
  static constexpr int kNoRoute = -1;

  explicit SubsetRoutes(const RouteProblem& problem);

  // The moves of the best flight through exactly `mask` back to the base (no landing), or
  // kNoRoute where no such flight lands.
  int length(std::uint32_t mask) const { return length_[mask]; }
  // That flight's PoIs (by index) in visiting order. Precondition: length(mask) != kNoRoute.
  std::vector<int> order(std::uint32_t mask) const;

 private:
  const RouteProblem& problem_;
  int n_ = 0;
  std::vector<std::uint16_t> best_;      // [mask * n + last]: fewest moves from the base, or unreached
  std::vector<std::int8_t> previous_;    // [mask * n + last]: the PoI bit before `last`, or -1
  std::vector<int> length_;              // [mask]
  std::vector<std::int8_t> last_;        // [mask]: the last PoI bit of the best flight, or -1
};

}  // namespace farlab
