#include "planners/oracle/fleet_partition.h"

#include <algorithm>
#include <bit>
#include <limits>

namespace farlab {

namespace {

constexpr int kInfinite = std::numeric_limits<int>::max() / 2;

// One more UAV on top of `before` (the best of j UAVs per set): per set T, the best over the
// sets S of T that hold T's lowest PoI, S for the new UAV and T \ S for the others; `combine`
// adds a cost to a value. Fills `choice` with the S taken.
template <class Combine>
void add_uav(std::span<const int> cost, const std::vector<int>& before, std::vector<int>& after,
             std::vector<std::uint32_t>& choice, int empty_value, int limit, const Combine& combine) {
  const std::uint32_t masks = static_cast<std::uint32_t>(cost.size());
  after.assign(masks, kInfinite);
  choice.assign(masks, 0);
  after[0] = empty_value;
  for (std::uint32_t set = 1; set < masks; ++set) {
    const std::uint32_t low = set & (~set + 1), rest = set ^ low;
    int best = kInfinite;
    std::uint32_t taken = 0;
    for (std::uint32_t sub = rest;; sub = (sub - 1) & rest) {
      const std::uint32_t mine = sub | low;
      const int c = cost[mine];
      if (c != kNoFlight && c <= limit && before[set ^ mine] < kInfinite) {
        const int value = combine(c, before[set ^ mine]);
        if (value < best) {
          best = value;
          taken = mine;
        }
      }
      if (sub == 0) break;
    }
    after[set] = best;
    choice[set] = taken;
  }
}

}  // namespace

FleetPartition best_partition(std::span<const int> cost, int k) {
  const std::uint32_t masks = static_cast<std::uint32_t>(cost.size());
  // The largest cost first: min over splits of the max is a decomposable recursion.
  std::vector<int> one(masks), many, next;
  std::vector<std::uint32_t> choice;
  for (std::uint32_t set = 0; set < masks; ++set) one[set] = cost[set] == kNoFlight ? kInfinite : cost[set];
  many = one;
  for (int j = 2; j <= k; ++j) {
    add_uav(cost, many, next, choice, cost[0], kInfinite, [](int c, int v) { return std::max(c, v); });
    many.swap(next);
  }
  FleetPartition best;
  std::uint32_t chosen = 0;
  best.makespan = kInfinite;
  for (std::uint32_t set = 0; set < masks; ++set) {
    if (many[set] >= kInfinite) continue;
    const int count = std::popcount(set);
    if (count > best.visited || (count == best.visited && many[set] < best.makespan)) {
      best.visited = count;
      best.makespan = many[set];
      chosen = set;
    }
  }

  // Then the smallest sum with no set above that largest cost; every split is kept per UAV count
  // to walk back through.
  const int limit = best.makespan;
  std::vector<std::vector<int>> sum(static_cast<std::size_t>(k) + 1);
  std::vector<std::vector<std::uint32_t>> split(static_cast<std::size_t>(k) + 1);
  sum[1].assign(masks, kInfinite);
  for (std::uint32_t set = 0; set < masks; ++set)
    if (cost[set] != kNoFlight && cost[set] <= limit) sum[1][set] = cost[set];
  for (int j = 2; j <= k; ++j)
    add_uav(cost, sum[j - 1], sum[j], split[j], j * cost[0], limit, [](int c, int v) { return c + v; });
  best.uav_steps = kInfinite;
  for (std::uint32_t set = 0; set < masks; ++set)
    if (std::popcount(set) == best.visited && sum[k][set] < best.uav_steps) {
      best.uav_steps = sum[k][set];
      chosen = set;
    }
  for (int j = k; j >= 2; --j) {
    const std::uint32_t mine = split[j][chosen];
    best.masks.push_back(mine);
    chosen ^= mine;
  }
  best.masks.push_back(chosen);
  return best;
}

}  // namespace farlab
