#include "sim/fire_timeline.h"

#include <algorithm>
#include <cmath>

#include "sim/fire_spread.h"
#include "sim/portable_math.h"

namespace farlab {

double spread_probability(const Dynamics& d, int dx, int dy) {
  const int wx = kWindDx[static_cast<int>(d.wind_to)], wy = kWindDy[static_cast<int>(d.wind_to)];
  const double cos_theta = (dx * wx + dy * wy) / (std::sqrt(static_cast<double>(dx * dx + dy * dy)) *
                                                  std::sqrt(static_cast<double>(wx * wx + wy * wy)));
  // Alexandridis et al. (2008): f_w = exp(V (c1 + c2 (cos theta - 1))), c1 = 0.045, c2 = 0.131.
  return std::min(1.0, d.p_burn * portable::exp(d.wind_speed * (0.045 + 0.131 * (cos_theta - 1))));
}

double fire_tick_bound(const Scenario& s) {
  // The battery loses at least E_base a step, and an episode ends once it is empty: at most
  // CE / E_base steps, plus one for the rounding of the sum.
  double steps = std::floor(s.params.CE / s.params.E_base) + 1;
  if (s.params.max_steps) steps = std::min(steps, static_cast<double>(*s.params.max_steps));
  return std::floor(steps / s.dynamics->every);
}

FireTimeline::FireTimeline(const Scenario& s) : width_(s.width) {
  const int n = s.width * s.height;
  const Dynamics& d = *s.dynamics;
  const auto index = [&](Cell c) { return c.y * s.width + c.x; };
  std::vector<std::uint8_t> burnable(n, 1);
  for (Cell c : s.obstacles) burnable[index(c)] = 0;
  for (Cell c : s.no_fly) burnable[index(c)] = 0;  // SPEC section 8: fire does not burn there
  burnable[index(s.base)] = 0;
  const FireSpread rule(s.width, s.height, std::move(burnable), d);
  FireFront fire = rule.no_fire();
  for (Cell c : s.fires) rule.ignite(fire, index(c), 0);

  const int ticks = static_cast<int>(std::min(fire_tick_bound(s), static_cast<double>(kMaxFireTicks)));
  // An empty front: no burnable cell touches the fire any more, nothing can ignite.
  for (int k = 1; k <= ticks && d.p_burn > 0 && !fire.front.empty(); ++k)
    if (rule.spread(fire, d.seed, k) > 0) last_tick_ = k;
  arrival_ = std::move(fire.arrival);

  for (int c = 0; c < n; ++c)
    if (arrival_[c] != kNeverBurns) order_.push_back(c);
  std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return arrival_[a] < arrival_[b]; });
  burning_until_.assign(last_tick_ + 1, 0);
  for (int t = 0, i = 0; t <= last_tick_; ++t) {
    while (i < static_cast<int>(order_.size()) && arrival_[order_[i]] <= t) ++i;
    burning_until_[t] = i;
  }
}

std::span<const int> FireTimeline::burning_cells(int tick) const {
  if (burning_until_.empty()) return {};
  return std::span(order_).first(burning_until_[std::min(tick, last_tick_)]);
}

long FireTimeline::fire_distance2(int cell, int tick) const {
  return farlab::fire_distance2(width_, cell, burning_cells(tick));
}

}  // namespace farlab
