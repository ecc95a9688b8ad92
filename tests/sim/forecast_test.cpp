#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim/fire_random.h"
#include "sim/fire_realisation.h"
#include "sim/forecast.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

// A windy fire that ticks after every step, PoIs around it.
Scenario windy_field(bool flee = false) {
  Scenario s = testing::ascii_field({
      "B.......",
      "........",
      "..P...O.",
      "....F...",
      "...P....",
      ".O......",
      ".P....P.",
      "........",
  });
  s.dynamics = Dynamics{.every = 1, .p_burn = 0.3, .wind_to = Wind::NE, .wind_speed = 4, .seed = 11, .flee = flee};
  return s;
}

// The state after `ticks` fire ticks with the UAV held on the base.
EpisodeState after_ticks(const Field& field, int ticks) {
  EpisodeState s = start_episode(field);
  for (int k = 0; k < ticks; ++k) fire_tick(field, s);
  return s;
}

// Member j of a forecast from the start draws u(mix(seed ^ j), k, c), as the realisation of
// that seed does: its ignitions are the realisation's up to the horizon.
TEST(Forecast, MembersFromTheStartAreTheRealisationsOfTheirSeeds) {
  const Field field(windy_field());
  const EpisodeState start = start_episode(field);
  const Forecast f = forecast_fire(Present(field, start), {.members = 20, .ticks = 12, .seed = 5});
  for (int j = 0; j < f.members(); ++j) {
    const Field realisation = fire_realisation(field, mix(5 ^ static_cast<std::uint64_t>(j)));
    for (int c = 0; c < field.cell_count(); ++c) {
      const int tick = realisation.fire().ignition_tick(c);
      EXPECT_EQ(f.ignition_ticks(j)[c], tick <= 12 ? tick : kNeverBurns) << "member " << j << " cell " << c;
    }
    for (int poi = 0; poi < field.poi_count(); ++poi) {
      const int tick = realisation.fire().ignition_tick(field.index(field.pois()[poi].cell));
      EXPECT_EQ(f.lost_tick(j, poi), tick <= 12 ? tick : kNeverBurns) << "member " << j << " PoI " << poi;
    }
  }
}

// With flee, member j moves the PoIs as the realisation of its seed does with the UAV held.
TEST(Forecast, FleeingMembersFromTheStartAreTheRealisationsOfTheirSeeds) {
  const Field field(windy_field(true));
  const EpisodeState start = start_episode(field);
  const Forecast f = forecast_fire(Present(field, start), {.members = 20, .ticks = 12, .seed = 9});
  int lost = 0;
  for (int j = 0; j < f.members(); ++j) {
    const Field realisation = fire_realisation(field, mix(9 ^ static_cast<std::uint64_t>(j)));
    std::vector<int> lost_tick(field.poi_count(), kNeverBurns);
    EpisodeState s = start_episode(realisation);
    for (int k = 1; k <= 12; ++k) {
      fire_tick(realisation, s);
      for (int poi = 0; poi < field.poi_count(); ++poi)
        if (s.lost.contains(poi) && lost_tick[poi] == kNeverBurns) lost_tick[poi] = k;
    }
    for (int poi = 0; poi < field.poi_count(); ++poi) {
      EXPECT_EQ(f.lost_tick(j, poi), lost_tick[poi]) << "member " << j << " PoI " << poi;
      lost += lost_tick[poi] != kNeverBurns;
    }
  }
  EXPECT_GT(lost, 0);  // the test sees PoIs lost while they flee
}

// (a) From the start, p_burning is the frequency over independent realisations, within the
// sampling error of both (4.5 sigma of the difference, pooled).
TEST(Forecast, PBurningAgreesWithIndependentRealisations) {
  const Field field(windy_field());
  const EpisodeState start = start_episode(field);
  constexpr int kMembers = 4000, kRealisations = 2000, kTicks = 6;
  const Forecast f = forecast_fire(Present(field, start), {.members = kMembers, .ticks = kTicks, .seed = 3});
  std::vector<int> burning(static_cast<std::size_t>(kTicks) * field.cell_count(), 0);
  std::vector<int> lost(static_cast<std::size_t>(kTicks) * field.poi_count(), 0);
  for (int r = 0; r < kRealisations; ++r) {
    const Field realisation = fire_realisation(field, 1000 + static_cast<std::uint64_t>(r));
    for (int t = 1; t <= kTicks; ++t) {
      for (int c = 0; c < field.cell_count(); ++c)
        burning[(t - 1) * field.cell_count() + c] += realisation.fire().burning(c, t);
      for (int poi = 0; poi < field.poi_count(); ++poi)
        lost[(t - 1) * field.poi_count() + poi] += realisation.burnt_pois(t).contains(poi);
    }
  }
  const auto agree = [](double p, double q) {
    const double pooled = (p * kMembers + q * kRealisations) / (kMembers + kRealisations);
    const double sigma = std::sqrt(pooled * (1 - pooled) * (1.0 / kMembers + 1.0 / kRealisations));
    return sigma == 0 ? p == q : std::abs(p - q) < 4.5 * sigma;
  };
  int uncertain = 0;
  for (int t = 1; t <= kTicks; ++t) {
    for (int c = 0; c < field.cell_count(); ++c) {
      const double p = f.p_burning(t, c), q = burning[(t - 1) * field.cell_count() + c] / double(kRealisations);
      EXPECT_TRUE(agree(p, q)) << "tick " << t << " cell " << c << ": " << p << " vs " << q;
      uncertain += p > 0.05 && p < 0.95;
    }
    for (int poi = 0; poi < field.poi_count(); ++poi) {
      const double p = f.p_lost(poi, t), q = lost[(t - 1) * field.poi_count() + poi] / double(kRealisations);
      EXPECT_TRUE(agree(p, q)) << "tick " << t << " PoI " << poi << ": " << p << " vs " << q;
    }
  }
  EXPECT_GT(uncertain, 20);  // the comparison is not only of cells surely burning or surely not
}

// (b) Two realisations whose fire agrees up to tick t and differs after: the forecasts from
// their presents at t are the same, and every member holds the fire of now.
TEST(Forecast, ReadsThePresentNeverTheRealisationsFuture) {
  Scenario s = testing::ascii_field({"B....", ".....", ".....", "...P.", "....F"});
  s.dynamics = Dynamics{.every = 1, .p_burn = 0.25};
  const Field field(s);
  constexpr int kTick = 2;
  std::map<std::vector<int>, std::uint64_t> first_seed;  // the sorted fire at kTick, with some spread
  std::optional<std::pair<std::uint64_t, std::uint64_t>> pair;
  for (std::uint64_t seed = 1; seed < 3000 && !pair; ++seed) {
    const Field r = fire_realisation(field, seed);
    std::vector<int> now(r.fire().burning_cells(kTick).begin(), r.fire().burning_cells(kTick).end());
    if (now.size() < 3) continue;
    std::sort(now.begin(), now.end());
    const auto [at, inserted] = first_seed.try_emplace(now, seed);
    if (!inserted &&
        !std::ranges::equal(fire_realisation(field, at->second).fire().arrival_ticks(), r.fire().arrival_ticks()))
      pair.emplace(at->second, seed);
  }
  ASSERT_TRUE(pair);
  const Field a = fire_realisation(field, pair->first), b = fire_realisation(field, pair->second);
  const EpisodeState state_a = after_ticks(a, kTick), state_b = after_ticks(b, kTick);
  ASSERT_EQ(state_a, state_b);
  const Forecast fa = forecast_fire(Present(a, state_a), {.members = 200, .ticks = 8, .seed = 4});
  const Forecast fb = forecast_fire(Present(b, state_b), {.members = 200, .ticks = 8, .seed = 4});
  EXPECT_EQ(fa.from_tick(), kTick);
  for (int j = 0; j < fa.members(); ++j) {
    EXPECT_TRUE(std::ranges::equal(fa.ignition_ticks(j), fb.ignition_ticks(j))) << "member " << j;
    for (int c = 0; c < field.cell_count(); ++c)
      EXPECT_EQ(fa.ignition_ticks(j)[c] <= kTick, a.fire().burning(c, kTick)) << "member " << j << " cell " << c;
    EXPECT_EQ(fa.lost_tick(j, 0), fb.lost_tick(j, 0));
  }
  for (int t = kTick; t <= kTick + 8; ++t)
    for (int c = 0; c < field.cell_count(); ++c) EXPECT_EQ(fa.p_burning(t, c), fb.p_burning(t, c));
}

// (c) With flee, members start from where the PoIs stand now and lose them where they have fled to.
TEST(Forecast, FleeingPoisStartFromWhereTheyStandNow) {
  const Field field(windy_field(true));
  const EpisodeState now = after_ticks(field, 4);
  ASSERT_NE(now.poi_cells, start_episode(field).poi_cells);  // some PoI has fled
  const Forecast f = forecast_fire(Present(field, now), {.members = 300, .ticks = 10, .seed = 2});
  for (int poi = 0; poi < field.poi_count(); ++poi) {
    if (!f.waiting(poi)) {
      EXPECT_EQ(f.p_lost(poi, f.from_tick()), 1.0);
      continue;
    }
    EXPECT_EQ(f.p_lost(poi, f.from_tick()), 0.0);
    for (int j = 0; j < f.members(); ++j) {
      const int lost = f.lost_tick(j, poi);
      EXPECT_TRUE(lost == kNeverBurns || (lost > 4 && lost <= 14)) << lost;
    }
    for (int t = 5; t <= 14; ++t) EXPECT_LE(f.p_lost(poi, t - 1), f.p_lost(poi, t));
  }
}

// (d) The same request gives the same numbers; another seed other members.
TEST(Forecast, TheSameSeedGivesTheSameNumbers) {
  const Field field(windy_field(true));
  const EpisodeState now = after_ticks(field, 2);
  const Forecast f = forecast_fire(Present(field, now), {.members = 100, .ticks = 10, .seed = 8});
  const Forecast g = forecast_fire(Present(field, now), {.members = 100, .ticks = 10, .seed = 8});
  const Forecast h = forecast_fire(Present(field, now), {.members = 100, .ticks = 10, .seed = 9});
  bool other = false;
  for (int j = 0; j < f.members(); ++j) {
    EXPECT_TRUE(std::ranges::equal(f.ignition_ticks(j), g.ignition_ticks(j)));
    other |= !std::ranges::equal(f.ignition_ticks(j), h.ignition_ticks(j));
    for (int poi = 0; poi < field.poi_count(); ++poi) EXPECT_EQ(f.lost_tick(j, poi), g.lost_tick(j, poi));
  }
  EXPECT_TRUE(other);
  for (int c = 0; c < field.cell_count(); ++c) EXPECT_EQ(f.median_ignition(c), g.median_ignition(c));
}

// (e) p_burn 1 without wind: one ring a tick around the source, an obstacle in the way delaying
// the corner behind it by a tick; the base and the obstacle never burn.
TEST(Forecast, PBurnOneByHand) {
  Scenario s = testing::ascii_field({"B....", ".....", "..F..", ".O...", "P...."});
  s.dynamics = Dynamics{.every = 1, .p_burn = 1};
  const Field field(s);
  const EpisodeState start = start_episode(field);
  const Forecast f = forecast_fire(Present(field, start), {.members = 7, .ticks = 3, .seed = 1});
  constexpr int B = kNeverBurns;
  const std::vector<int> arrival = {B, 2, 2, 2, 2,  //
                                    2, 1, 1, 1, 2,  //
                                    2, 1, 0, 1, 2,  //
                                    2, B, 1, 1, 2,  //
                                    3, 2, 2, 2, 2};
  for (int c = 0; c < field.cell_count(); ++c) {
    EXPECT_EQ(f.median_ignition(c), arrival[c]) << c;
    for (int t = 0; t <= 3; ++t) EXPECT_EQ(f.p_burning(t, c), arrival[c] <= t ? 1.0 : 0.0) << c << " at " << t;
  }
  for (int j = 0; j < f.members(); ++j) EXPECT_TRUE(std::ranges::equal(f.ignition_ticks(j), arrival));
  EXPECT_EQ(f.p_lost(0, 2), 0.0);
  EXPECT_EQ(f.p_lost(0, 3), 1.0);
  const Forecast shorter = forecast_fire(Present(field, start), {.members = 7, .ticks = 2, .seed = 1});
  EXPECT_EQ(shorter.median_ignition(field.index({0, 4})), kNeverBurns);
  EXPECT_EQ(shorter.lost_tick(3, 0), kNeverBurns);
}

TEST(Forecast, PoisNotWaitingKeepThePresentsState) {
  const Field field(windy_field());
  EpisodeState now = after_ticks(field, 1);
  now.visited.insert(1);
  now.lost.insert(2);
  const Forecast f = forecast_fire(Present(field, now), {.members = 10, .ticks = 5, .seed = 1});
  EXPECT_FALSE(f.waiting(1));
  EXPECT_FALSE(f.waiting(2));
  EXPECT_TRUE(f.waiting(0));
  for (int j = 0; j < f.members(); ++j) {
    EXPECT_EQ(f.lost_tick(j, 1), kNeverBurns);
    EXPECT_EQ(f.lost_tick(j, 2), 1);
  }
  EXPECT_EQ(f.p_lost(1, 6), 0.0);
  EXPECT_EQ(f.p_lost(2, 1), 1.0);
}

TEST(Forecast, AStaticFieldHasNothingToForecast) {
  const Field field(testing::ascii_field({"B..", ".F.", "..P"}));
  const EpisodeState start = start_episode(field);
  EXPECT_THROW(forecast_fire(Present(field, start), {}), std::invalid_argument);
}

}  // namespace
}  // namespace farlab
