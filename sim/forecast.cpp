#include "sim/forecast.h"

#include <algorithm>
#include <stdexcept>

#include "sim/fire_random.h"
#include "sim/fire_spread.h"
#include "sim/flee.h"

namespace farlab {

namespace {

// A member's fire as flee() reads it: every cell ignited so far burns.
struct MemberFire {
  const FireFront& fire;
  int width;
  bool burning(int cell) const { return fire.arrival[cell] != kNeverBurns; }
  long fire_distance2(int cell) const { return farlab::fire_distance2(width, cell, fire.burning); }
};

// Turns counts of first events per tick row ([tick - from_tick][item]) into counts by that tick.
void accumulate_rows(std::vector<int>& counts, int items) {
  for (std::size_t i = static_cast<std::size_t>(items); i < counts.size(); ++i) counts[i] += counts[i - items];
}

}  // namespace

Forecast forecast_fire(const Present& present, const ForecastRequest& request) {
  const FieldDefinition& field = present.field();
  if (!field.dynamic()) throw std::invalid_argument("forecast needs a spreading fire (dynamics): the field is static");
  if (request.members < 1) throw std::invalid_argument("forecast needs at least one member");
  if (request.ticks < 0) throw std::invalid_argument("forecast needs 0 or more ticks");
  const EpisodeState& now = present.state();
  Forecast f;
  f.members_ = request.members;
  f.ticks_ = request.ticks;
  f.from_tick_ = now.tick;
  f.from_step_ = now.steps;
  f.seed_ = request.seed;
  const int n = f.cell_count_ = field.cell_count();
  const int pois = f.poi_count_ = field.poi_count();

  std::vector<std::uint8_t> burnable(n);
  for (int c = 0; c < n; ++c) burnable[c] = field.burnable(c);
  const FireSpread rule(field.width(), field.height(), std::move(burnable), field.fire_model());
  FireFront start = rule.no_fire();
  for (const int c : present.burning_cells()) rule.ignite(start, c, f.from_tick_);

  f.lost_ticks_.resize(pois);
  for (int poi = 0; poi < pois; ++poi)
    f.lost_ticks_[poi] = present.waiting(poi)     ? Forecast::kWaitingNow
                         : now.lost.contains(poi) ? f.from_tick_
                                                  : kNeverBurns;

  const std::size_t members = static_cast<std::size_t>(f.members_);
  f.ignitions_.resize(members * n);
  f.member_lost_.assign(members * pois, kNeverBurns);
  const int horizon = f.from_tick_ + f.ticks_;
  FireFront fire;
  EpisodeState state;
  for (std::size_t j = 0; j < members; ++j) {
    fire = start;  // into the buffers of the member before: no allocation per member or tick
    const std::uint64_t seed = mix(request.seed ^ j);
    int* lost = f.member_lost_.data() + j * pois;  // no element to take the address of without PoIs
    if (field.flee()) state = now;
    // Once the front is empty nothing can ignite, and no PoI can be lost.
    for (int k = f.from_tick_ + 1; k <= horizon && !fire.front.empty(); ++k) {
      rule.spread(fire, seed, k);
      if (!field.flee()) continue;
      const MemberFire member{fire, field.width()};
      lose_pois_on_fire(field, member, state, [&](int poi) { lost[poi] = k; });
      flee(field, member, state);
    }
    std::copy(fire.arrival.begin(), fire.arrival.end(), f.ignitions_.begin() + static_cast<std::ptrdiff_t>(j * n));
    if (!field.flee())
      for (int poi = 0; poi < pois; ++poi)
        if (f.waiting(poi)) lost[poi] = fire.arrival[present.poi_cell(poi)];
  }

  const std::size_t rows = static_cast<std::size_t>(f.ticks_) + 1;
  f.burning_count_.assign(rows * n, 0);
  for (std::size_t j = 0; j < members; ++j)
    for (int c = 0; c < n; ++c)
      if (const int tick = f.ignitions_[j * n + c]; tick != kNeverBurns)
        ++f.burning_count_[static_cast<std::size_t>(tick - f.from_tick_) * n + c];
  accumulate_rows(f.burning_count_, n);
  f.lost_count_.assign(rows * pois, 0);
  for (std::size_t j = 0; j < members; ++j)
    for (int poi = 0; poi < pois; ++poi)
      if (const int tick = f.lost_tick(static_cast<int>(j), poi); tick != kNeverBurns)
        ++f.lost_count_[static_cast<std::size_t>(tick - f.from_tick_) * pois + poi];
  accumulate_rows(f.lost_count_, pois);

  const int half = (f.members_ + 1) / 2;
  f.median_.assign(n, kNeverBurns);
  for (int c = 0; c < n; ++c)
    for (std::size_t row = 0; row < rows; ++row)
      if (f.burning_count_[row * n + c] >= half) {
        f.median_[c] = f.from_tick_ + static_cast<int>(row);
        break;
      }
  return f;
}

}  // namespace farlab
