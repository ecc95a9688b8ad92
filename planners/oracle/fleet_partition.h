#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace farlab {

// The best split of PoIs among a fleet, exactly.
struct FleetPartition {
  std::vector<std::uint32_t> masks;  // one set of PoI bits per UAV, some empty
  int visited = 0;
  int makespan = 0;   // the largest cost of a set
  int uav_steps = 0;  // the costs summed
};

// A set no UAV can fly (cost_of's value for it).
inline constexpr int kNoFlight = -1;

// The sets of `k` UAVs, disjoint, that visit the most PoIs, then have the smallest largest
// cost, then the smallest sum of costs (the oracle's order on fleets, SPEC section 10), given
// each set's cost (`cost[mask]`: a UAV's joint steps to fly exactly that set and land, or
// kNoFlight; cost[0] is the landing at once): subset convolution over the 3^n ways of splitting
// a set in two, k - 1 times for the largest cost, then k - 1 times for the sum under it.
FleetPartition best_partition(std::span<const int> cost, int k);

}  // namespace farlab
