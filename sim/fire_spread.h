#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sim/dynamics.h"

namespace farlab {

// One fire as it spreads: when each cell ignited and which cells may ignite on the next tick.
// Kept incrementally, so that a tick costs the front, not the field (forecasts run thousands).
struct FireFront {
  std::vector<int> arrival;              // per cell: the tick it ignited, kNeverBurns while it has not
  std::vector<std::uint8_t> neighbours;  // per cell: a bit for each of its 8 neighbours that burns
  std::vector<int> front;                // burnable cells that touched the fire while unburnt
  std::vector<int> burning;              // the cells burning, in the order they ignited
  std::vector<int> ignited;              // the ignitions of the tick under way, applied after all are decided
};

// SPEC section 7's spread rule on one grid, in one place for the realisation (FireTimeline) and
// for forecasts: on tick k a burnable cell c that is not burning and has burning neighbours n
// ignites if u(seed, k, c) < 1 - prod_n (1 - p_n), decided on the map before the tick.
class FireSpread {
 public:
  FireSpread() = default;
  // The rule on a width x height grid whose cells may catch fire where `burnable` is 1, with the
  // p_burn and wind of `dynamics` (its seed is not used: each tick names its own).
  FireSpread(int width, int height, std::vector<std::uint8_t> burnable, const Dynamics& dynamics);

  // A fire on this grid with nothing burning.
  FireFront no_fire() const;
  // Sets `cell` burning from `tick` (a fire source, or fire the present shows), whether or not
  // the rule would let it catch fire.
  void ignite(FireFront& fire, int cell, int tick) const;
  // Tick `tick` of the fire drawn from `seed`: the cells the rule ignites, all decided before
  // any is set. Returns how many ignited.
  int spread(FireFront& fire, std::uint64_t seed, int tick) const;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> burnable_;
  // 1 - prod (1 - p_n) for each set of burning neighbours (FireFront::neighbours), the product
  // taken in one fixed order so that every caller rounds alike.
  std::array<double, 256> ignition_chance_{};
};

}  // namespace farlab
