#pragma once

#include <climits>
#include <span>
#include <vector>

#include "sim/fire_distance.h"
#include "sim/scenario.h"

namespace farlab {

// A fire tick the fire never reaches: cells that never burn, within the horizon or at all.
inline constexpr int kNeverBurns = INT_MAX;
// The most ticks an episode may have: beyond it, compiling the fire would take too long.
inline constexpr int kMaxFireTicks = 20000;

// p_n of SPEC section 7: the chance that a burning cell ignites its neighbour at offset (dx, dy)
// on one tick, with the wind (cos theta between the wind and the offset, in doubles).
double spread_probability(const Dynamics& dynamics, int dx, int dy);

// The most fire ticks an episode on the scenario can reach: its step bound (max_steps, or the
// battery's CE / E_base) over `every`. Precondition: scenario.dynamics.
double fire_tick_bound(const Scenario& scenario);

// One realisation of a scenario's fire (scenario + dynamics.seed), compiled once: the tick at
// which each cell ignites (the arrival-time map). The fire does not depend on the UAV, so an
// episode needs only the tick to know it. Without dynamics nothing spreads.
class FireTimeline {
 public:
  FireTimeline() = default;
  // Spreads the fire tick by tick up to the scenario's fire_tick_bound (or until nothing can
  // ignite any more). Precondition: a valid scenario.
  explicit FireTimeline(const Scenario& scenario);

  // The tick at which a cell (Field::index) starts burning: 0 for fire sources, kNeverBurns if never.
  int ignition_tick(int cell) const { return arrival_[cell]; }
  bool burning(int cell, int tick) const { return arrival_[cell] <= tick; }
  std::span<const int> arrival_ticks() const { return arrival_; }
  // The last tick on which some cell ignites; 0 if the fire never spreads.
  int last_tick() const { return last_tick_; }
  // The cells burning at a tick, in the order they ignited (ties by index).
  std::span<const int> burning_cells(int tick) const;
  // Squared distance between the centres of `cell` and the nearest cell burning at `tick`, or kNoFire.
  long fire_distance2(int cell, int tick) const;

 private:
  int width_ = 0;
  std::vector<int> arrival_;
  std::vector<int> order_;          // burning cells by ignition tick
  std::vector<int> burning_until_;  // per tick 0..last_tick_: how many of order_ burn by then
  int last_tick_ = 0;
};

}  // namespace farlab
