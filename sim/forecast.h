#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sim/present.h"

namespace farlab {

// What to forecast: how many members, how many ticks past the present, and the forecaster's own
// seed (a planner's or the user's; never the realisation's).
struct ForecastRequest {
  int members = 1000;
  int ticks = 30;
  std::uint64_t seed = 0;
};

// A forecast from the present (SPEC section 11): N members, each continuing the fire of now by
// section 7's rule for the ticks to come, member j drawing u(seed_j, k, c) with
// seed_j = mix(seed ^ j) and k the realisation's tick numbers. The rule is Markov in the burning
// cells, so the members are exact samples of the future given the present. With flee the
// members move the PoIs by the flee rule, the UAV held where it is now.
class Forecast {
 public:
  int members() const { return members_; }
  // The ticks to come: from_tick() + 1 .. from_tick() + ticks().
  int ticks() const { return ticks_; }
  // The present's tick and step.
  int from_tick() const { return from_tick_; }
  int from_step() const { return from_step_; }
  std::uint64_t forecast_seed() const { return seed_; }
  int cell_count() const { return cell_count_; }
  int poi_count() const { return poi_count_; }
  // Whether PoI `poi` waits in the present (neither visited nor lost).
  bool waiting(int poi) const { return lost_ticks_[poi] == kWaitingNow; }

  // Member `member`'s ignition tick of each cell: from_tick() for cells burning now (the
  // forecast starts from the present, not its past), kNeverBurns for cells not burning by the horizon.
  std::span<const int> ignition_ticks(int member) const {
    return std::span(ignitions_).subspan(static_cast<std::size_t>(member) * cell_count_, cell_count_);
  }
  // The tick at which waiting PoI `poi` is lost in member `member`, kNeverBurns if not within the
  // horizon. A PoI not waiting keeps the present's state: from_tick() if lost, kNeverBurns if visited.
  int lost_tick(int member, int poi) const {
    return waiting(poi) ? member_lost_[static_cast<std::size_t>(member) * poi_count_ + poi] : lost_ticks_[poi];
  }
  // The share of members in which `cell` burns at `tick` (from_tick() .. from_tick() + ticks()):
  // 1 for cells burning now, 0 for obstacles, the base and no-fly cells.
  double p_burning(int tick, int cell) const {
    return burning_count_[static_cast<std::size_t>(tick - from_tick_) * cell_count_ + cell] / double(members_);
  }
  // The share of members in which PoI `poi` is lost by `tick` (from_tick() .. from_tick() + ticks()).
  double p_lost(int poi, int tick) const {
    return lost_count_[static_cast<std::size_t>(tick - from_tick_) * poi_count_ + poi] / double(members_);
  }
  // The median over members of the cell's ignition tick (the lower one for an even count):
  // kNeverBurns if it burns by the horizon in fewer than half.
  int median_ignition(int cell) const { return median_[cell]; }

 private:
  friend Forecast forecast_fire(const Present& present, const ForecastRequest& request);
  // lost_ticks_ of a PoI that waits now: its lost ticks are the members'.
  static constexpr int kWaitingNow = -1;

  int members_ = 0;
  int ticks_ = 0;
  int from_tick_ = 0;
  int from_step_ = 0;
  std::uint64_t seed_ = 0;
  int cell_count_ = 0;
  int poi_count_ = 0;
  std::vector<int> ignitions_;      // member-major: [member][cell]
  std::vector<int> member_lost_;    // member-major: [member][poi]
  std::vector<int> lost_ticks_;     // per PoI: kWaitingNow, or its lost tick in every member
  std::vector<int> burning_count_;  // [tick - from_tick][cell]: members in which it burns by then
  std::vector<int> lost_count_;     // [tick - from_tick][poi]: members in which it is lost by then
  std::vector<int> median_;         // per cell
};

// The forecast of `request.members` members from `present` over `request.ticks` ticks. Throws
// std::invalid_argument on a static field (nothing spreads), or for fewer than 1 member or
// negative ticks.
Forecast forecast_fire(const Present& present, const ForecastRequest& request);

}  // namespace farlab
