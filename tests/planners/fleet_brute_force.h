#pragma once

#include <algorithm>
#include <vector>

#include "planners/oracle/fleet_value.h"
#include "sim/episode.h"

namespace farlab::testing {

// A bound no fleet flight beats by the oracle's order on fleets (SPEC section 10): over every
// assignment of the PoIs to K UAVs or to none, each UAV's fewest steps through its PoIs, in any
// order, by breadth-first search over (cell, own PoIs visited), another PoI's cell crossed as if
// it were not there and UAVs never in each other's way. Exponential: up to 6 PoIs or so.
inline FleetValue fleet_brute_force_best(const Field& field, int k) {
  const int pois = field.poi_count(), n = field.cell_count();
  const Params& p = field.params();
  // steps[set]: the fewest joint steps of one UAV that visits exactly `set` and lands, or -1.
  std::vector<int> steps(std::size_t{1} << pois, -1);
  for (unsigned set = 0; set < (1u << pois); ++set) {
    const unsigned own = static_cast<unsigned>(__builtin_popcount(set));
    std::vector<char> seen(static_cast<std::size_t>(n) << own, 0);
    std::vector<int> bit_of(pois, -1);
    for (int q = 0, b = 0; q < pois; ++q)
      if (set >> q & 1) bit_of[q] = b++;
    const unsigned full = (1u << own) - 1;
    std::vector<std::pair<int, unsigned>> layer = {{field.base_index(), 0u}}, next;
    seen[static_cast<std::size_t>(field.base_index()) << own] = 1;
    for (int length = 0; !layer.empty() && steps[set] < 0; ++length) {
      next.clear();
      for (auto [cell, mask] : layer) {
        const int count = __builtin_popcount(mask);
        if (p.CE - (length * p.E_base + count * p.alpha) <= kEmptyBattery) continue;
        if (cell == field.base_index() && mask == full) steps[set] = length + 1;
        for (int a = 0; a < 4; ++a) {
          const int to = field.target(cell, static_cast<Action>(a));
          if (to < 0 || field.blocked(to)) continue;
          const int poi = field.poi_at(to);
          const unsigned m = poi >= 0 && bit_of[poi] >= 0 ? mask | (1u << bit_of[poi]) : mask;
          char& s = seen[(static_cast<std::size_t>(to) << own) | m];
          if (!s) {
            s = 1;
            next.emplace_back(to, m);
          }
        }
      }
      layer.swap(next);
    }
  }
  // Every assignment: PoI q to UAV owner[q] - 1, or to none (0).
  FleetValue best{true, 0, 1, k};  // every UAV lands at once
  std::vector<int> owner(pois, 0);
  for (;;) {
    std::vector<unsigned> sets(k, 0);
    for (int q = 0; q < pois; ++q)
      if (owner[q] > 0) sets[owner[q] - 1] |= 1u << q;
    FleetValue v{true, 0, 0, 0};
    for (unsigned set : sets) {
      if (steps[set] < 0) v.landed = false;
      v.visited += __builtin_popcount(set);
      v.makespan = std::max(v.makespan, steps[set]);
      v.uav_steps += steps[set];
    }
    if (v.landed && v.better_than(best)) best = v;
    int q = 0;
    while (q < pois && ++owner[q] > k) owner[q++] = 0;
    if (q == pois) break;
  }
  return best;
}

}  // namespace farlab::testing
