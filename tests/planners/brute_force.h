#pragma once

#include <algorithm>
#include <limits>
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

// The best return (Eqs. 10-14) of any landing flight, by dynamic programming over every
// (cell, visited set) reachable in `length` steps, step by step, hovering allowed: the most
// reward gathered on the way to each, plus Eq. 11's landing on the base. The visit reward of a
// step depends only on the class and the visited set (Eq. 13), so the most reward per state is
// the best of every flight through it. Exponential in PoIs: small fields only.
inline double brute_force_best_return(const Field& field) {
  const int n = field.cell_count(), pois = field.poi_count();
  const Params& p = field.params();
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  const std::size_t states = static_cast<std::size_t>(n) << pois;
  std::vector<double> layer(states, kNone), next(states, kNone);
  layer[static_cast<std::size_t>(field.base_index()) << pois] = 0;
  unsigned low = 0;
  for (int k = 0; k < pois; ++k)
    if (field.pois()[k].risk == Risk::Low) low |= 1u << k;
  double best = kNone;
  for (int length = 0;; ++length) {
    bool any = false;
    std::fill(next.begin(), next.end(), kNone);
    for (int cell = 0; cell < n; ++cell)
      for (unsigned mask = 0; mask < (1u << pois); ++mask) {
        const double here = layer[(static_cast<std::size_t>(cell) << pois) | mask];
        if (here == kNone) continue;
        const int count = __builtin_popcount(mask);
        const bool alive = p.CE - (length * p.E_base + count * p.alpha) > kEmptyBattery &&
                           (!p.max_steps || length + 1 <= *p.max_steps);
        if (!alive) continue;
        any = true;
        if (cell == field.base_index()) best = std::max(best, here + 2.0 * count);
        const auto reach = [&](int to, unsigned m, double reward) {
          double& slot = next[(static_cast<std::size_t>(to) << pois) | m];
          slot = std::max(slot, here + reward);
        };
        reach(cell, mask, field.blind_reward());  // hovering
        for (int a = 0; a < 4; ++a) {
          const int to = field.target(cell, static_cast<Action>(a));
          if (to < 0 || field.blocked(to)) continue;
          const int poi = field.poi_at(to);
          if (poi >= 0 && !(mask >> poi & 1))
            reach(to, mask | (1u << poi),
                  visit_reward(p, field.pois()[poi].risk, field.count(Risk::Low) - __builtin_popcount(mask & low)));
          else
            reach(to, mask, field.blind_reward());
        }
      }
    if (!any) return best;
    layer.swap(next);
  }
}

}  // namespace farlab::testing
