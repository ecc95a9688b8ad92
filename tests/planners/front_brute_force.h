#pragma once

#include <algorithm>
#include <bit>
#include <limits>
#include <vector>

#include "planners/front/objective_point.h"
#include "planners/route_flight.h"

namespace farlab::testing {

// The front of a small static field by exhausting every flight step by step: breadth-first over
// (steps, cell, visited set), moving or hovering, keeping per state the least sum of HR rescue
// steps (flights in the same state at the same step have the same futures, so the least sum
// is never worse). Every landing is a point; the non-dominated ones, one per objective vector,
// are the front. Collisions are left out: hovering does what one does for less battery.
// Exponential in PoIs: at most 8, and a small battery.
inline std::vector<ObjectivePoint> brute_force_front(const Field& field) {
  const Params& p = field.params();
  const int cells = field.cell_count(), pois = field.poi_count();
  const std::size_t states = static_cast<std::size_t>(cells) << pois;
  constexpr int kNone = std::numeric_limits<int>::max();
  unsigned high = 0;
  for (int k = 0; k < pois; ++k)
    if (field.pois()[k].risk == Risk::High) high |= 1u << k;
  std::vector<ObjectivePoint> landings;
  std::vector<int> layer(states, kNone), next(states);
  layer[static_cast<std::size_t>(field.base_index()) << pois] = 0;
  for (int moves = 0;; ++moves) {
    bool any = false;
    std::fill(next.begin(), next.end(), kNone);
    for (int cell = 0; cell < cells; ++cell)
      for (unsigned mask = 0; mask < (1u << pois); ++mask) {
        const int hr = layer[(static_cast<std::size_t>(cell) << pois) | mask];
        if (hr == kNone || !route_lands(p, moves, std::popcount(mask))) continue;
        any = true;
        if (cell == field.base_index()) {
          ObjectivePoint o;
          o.visited = std::popcount(mask);
          o.steps = moves + 1;
          o.coverage = pois == 0 ? 1.0 : static_cast<double>(o.visited) / pois;
          o.battery_left = std::max(0.0, p.CE - (o.steps * p.E_base + o.visited * p.alpha));
          o.energy = o.battery_left / p.CE;
          o.hr_step_sum = hr;
          o.hr_visited = std::popcount(mask & high);
          o.returned = true;
          landings.push_back(o);
        }
        const auto reach = [&](int to, unsigned m, int h) {
          int& slot = next[(static_cast<std::size_t>(to) << pois) | m];
          slot = std::min(slot, h);
        };
        reach(cell, mask, hr);  // hover
        for (int a = 0; a < 4; ++a) {
          const int to = field.target(cell, static_cast<Action>(a));
          if (to < 0 || field.blocked(to) || field.closed()[to]) continue;
          const int poi = field.poi_at(to);
          if (poi >= 0 && !(mask >> poi & 1))
            reach(to, mask | 1u << poi, hr + ((high >> poi & 1) ? moves + 1 : 0));
          else
            reach(to, mask, hr);
        }
      }
    if (!any) break;
    layer.swap(next);
  }
  std::vector<ObjectivePoint> front;
  for (std::size_t i = 0; i < landings.size(); ++i) {
    bool kept = true;
    for (std::size_t j = 0; j < landings.size() && kept; ++j)
      kept = !dominates(landings[j], landings[i]) && !(j < i && same_objectives(landings[j], landings[i]));
    if (kept) front.push_back(landings[i]);
  }
  return front;
}

}  // namespace farlab::testing
