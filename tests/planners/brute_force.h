#pragma once

#include <vector>

#include "sim/episode.h"

namespace farlab::testing {

// The best any flight can do, by breadth-first search over every (cell, visited set) reachable
// step by step, never colliding or idling: the most PoIs visited in a flight that lands,
// then the fewest steps (landing included). Exponential in PoIs: small fields only.
struct BruteForceBest {
  int visited = 0;
  int steps = 1;  // landing at once
};

inline BruteForceBest brute_force_best(const Field& field) {
  const int n = field.cell_count(), pois = field.poi_count();
  const Params& p = field.params();
  BruteForceBest best;
  std::vector<char> seen(static_cast<std::size_t>(n) << pois, 0);
  std::vector<std::pair<int, unsigned>> layer = {{field.base_index(), 0u}}, next;
  seen[static_cast<std::size_t>(field.base_index()) << pois] = 1;
  for (int length = 0; !layer.empty(); ++length) {
    next.clear();
    for (auto [cell, mask] : layer) {
      const int count = __builtin_popcount(mask);
      // Landing needs battery left after `length` steps; the landing may use the last of it.
      const bool alive =
          p.CE - (length * p.E_base + count * p.alpha) > kEmptyBattery && (!p.max_steps || length + 1 <= *p.max_steps);
      if (!alive) continue;
      if (cell == field.base_index() && count > best.visited) best = {count, length + 1};
      for (int a = 0; a < 4; ++a) {
        const int to = field.target(cell, static_cast<Action>(a));
        if (to < 0 || field.blocked(to)) continue;
        const int poi = field.poi_at(to);
        const unsigned m = poi >= 0 ? mask | (1u << poi) : mask;
        char& s = seen[(static_cast<std::size_t>(to) << pois) | m];
        if (!s) {
          s = 1;
          next.emplace_back(to, m);
        }
      }
    }
    layer.swap(next);
  }
  return best;
}

}  // namespace farlab::testing
