// The oracle on a fleet (SPEC section 10): the exact split against a brute force, flights flown
// without UAV-UAV collisions and every UAV landing, a fleet of one as the lone oracle.
#include <gtest/gtest.h>

#include "planners/oracle/oracle_planner.h"
#include "sim/generation.h"
#include "sim/random.h"
#include "sim/trajectory.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/fleet_brute_force.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

Scenario with_fleet(Scenario s, int k) {
  s.fleet = k;
  return s;
}

std::unique_ptr<OraclePlanner> trained(const Scenario& s, std::string_view preset = "best") {
  auto oracle = std::make_unique<OraclePlanner>(std::make_shared<const Field>(s), testing::values_of("oracle", preset), 1);
  oracle->train({}, {}, {});
  return oracle;
}

// A small random field: 4x4..6x6, 1-6 PoIs, a tight battery on every third.
Scenario random_field(int trial, Rng& rng) {
  GenerationRequest r;
  r.width = 4 + static_cast<int>(rng.below(3));
  r.height = 4 + static_cast<int>(rng.below(3));
  r.counts.pois = 1 + static_cast<int>(rng.below(6));
  r.counts.fires = 1 + static_cast<int>(rng.below(2));
  r.counts.obstacles = static_cast<int>(rng.below(3));
  r.seed = static_cast<std::uint64_t>(trial);
  if (trial % 3 == 0) r.params.CE = 0.055 * (8 + static_cast<double>(rng.below(16)));
  return generate_scenario(r);
}

int lone_visited(const OraclePlanner& lone) {
  return replay(lone.field(), lone.route()).final_state.visited.size();
}

// What the simulator flies when the planner flies the fleet, closed loop.
FleetRecord flown(const OraclePlanner& oracle) { return greedy_fleet_episode(oracle); }

void expect_clean(const FleetRecord& r) {
  EXPECT_TRUE(r.metrics.fleet.returned);
  EXPECT_EQ(r.metrics.landed, r.size());
  EXPECT_EQ(r.metrics.fleet.collisions, 0);
}

TEST(OracleFleet, ExactSplitEqualsTheBruteForceAndFliesWithoutCollisions) {
  Rng rng(21);
  int exact = 0, split = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int k = 2 + trial % 2;
    const Scenario s = with_fleet(random_field(trial, rng), k);
    SCOPED_TRACE(s.name + " fleet " + std::to_string(k));
    const auto oracle = trained(s);
    const FleetRecord r = flown(*oracle);
    EXPECT_EQ(r, oracle->fleet_flight());  // the flight planned is the flight flown
    expect_clean(r);
    const FleetValue best = testing::fleet_brute_force_best(oracle->field(), k);
    const FleetValue got = fleet_value(r);
    // Never better than the best without UAVs in each other's way (a bound, as waiting costs).
    EXPECT_FALSE(got.better_than(best));
    EXPECT_EQ(got.visited, best.visited);
    if (oracle->exact()) {
      ++exact;
      EXPECT_EQ(got, best);
    }
    int flying = 0;
    for (int u = 0; u < k; ++u) flying += r.metrics.uavs[u].visited > 0;
    split += flying > 1;
  }
  // Most fields are proven, and on many the PoIs are shared among UAVs.
  EXPECT_GE(exact, 45);
  EXPECT_GE(split, 15);
}

TEST(OracleFleet, OfOneIsTheLoneOracle) {
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Scenario s = random_field(trial, rng);
    const auto one = trained(with_fleet(s, 1));
    const FleetRecord r = flown(*one);
    const EpisodeRecord lone = greedy_episode(*one);
    ASSERT_EQ(r.steps(), lone.steps());
    for (int k = 0; k < lone.steps(); ++k) EXPECT_EQ(r.actions[k][0], lone.actions[k]);
    EXPECT_TRUE(one->fleet_flight().actions.empty());
    EXPECT_EQ(one->summary(), trained(s)->summary());
  }
}

TEST(OracleFleet, TwoUavsRescueAtLeastTheLoneOraclesAndNeverSlowerForAsMany) {
  Rng rng(8);
  int faster = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Scenario s = random_field(100 + trial, rng);
    const auto lone = trained(s);
    const auto two = trained(with_fleet(s, 2));
    const FleetValue v = fleet_value(flown(*two));
    const int lone_steps = static_cast<int>(lone->route().size());
    ASSERT_GE(v.visited, lone_visited(*lone));
    // With more PoIs the fleet may fly longer than the lone UAV: a far PoI it could not also take.
    if (v.visited == lone_visited(*lone)) {
      EXPECT_LE(v.makespan, lone_steps);
    }
    faster += v.visited == lone_visited(*lone) && v.makespan < lone_steps;
  }
  EXPECT_GE(faster, 10);
}

TEST(OracleFleet, MorePoisMayTakeLongerThanTheLoneUav) {
  // A battery of 21 moves: the lone UAV takes one PoI, the near one (5 steps); two UAVs take both,
  // the far one in 21 steps: the most PoIs come before the makespan.
  Params p;
  p.CE = 1.2;
  const Scenario s = testing::ascii_field({"P.........B.P", "OOOOOOOOOOOOO"}, p);
  const auto lone = trained(s);
  ASSERT_EQ(lone_visited(*lone), 1);
  ASSERT_EQ(lone->route().size(), 5u);
  const auto two = trained(with_fleet(s, 2));
  const FleetRecord r = flown(*two);
  expect_clean(r);
  EXPECT_EQ(fleet_value(r), (FleetValue{true, 2, 21, 26}));
  EXPECT_TRUE(two->exact());
}

TEST(OracleFleet, OneUavWaitsOnTheBaseForTheOnlyWayOut) {
  // Both routes leave and enter the base through (1, 0): 12 moves to the east PoI and back, 10 to
  // the south one, each with its landing. Both cannot leave in step 1, so one hovers on the base (a
  // move out of the field): 25 UAV steps at best. The long route cannot land by step 13: it holds
  // (1, 0) after steps 1 and 11, and the short one, out after step 2 or 3, is back on (1, 0) after
  // step 10 or 11, where it meets it. The best: the short route first, the long one a step later,
  // landing after 14.
  const Scenario s = with_fleet(testing::ascii_field({"B.....P", "O......", ".......", "P......"}), 2);
  const auto oracle = trained(s);
  const FleetRecord r = flown(*oracle);
  expect_clean(r);
  const FleetValue v = fleet_value(r);
  EXPECT_EQ(v.visited, 2);
  EXPECT_EQ(v.makespan, 14);
  EXPECT_EQ(v.uav_steps, 25);
  EXPECT_FALSE(oracle->exact());  // the split's bound, 24 UAV steps, is not flown
  EXPECT_EQ(oracle->summary()["exact"], false);
}

TEST(OracleFleet, BeyondTheExactLimitTheLocalSearchFliesCleanAndCloseToExact) {
  const Preset& preset = *find_preset("forest8");
  int heuristic_makespans = 0, exact_makespans = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Scenario s = with_fleet(generate_preset_scenario(preset, *find_configuration(preset, 16), seed), 3);
    SCOPED_TRACE(s.name);
    auto values = testing::values_of("oracle", "best");
    values.set("fleet_exact_limit", "8");
    OraclePlanner oracle(std::make_shared<const Field>(s), values, 1);
    oracle.train({}, {}, {});
    const FleetRecord r = flown(oracle);
    expect_clean(r);
    EXPECT_FALSE(oracle.exact());
    const auto exact = trained(s);
    const FleetValue e = fleet_value(flown(*exact));
    // (The exact split flown may need a wait the heuristic's does not: either may land first.)
    EXPECT_EQ(fleet_value(r).visited, e.visited);
    heuristic_makespans += fleet_value(r).makespan;
    exact_makespans += e.makespan;
  }
  EXPECT_LE(heuristic_makespans, exact_makespans * 11 / 10);
}

TEST(OracleFleet, SaveAndLoadGiveTheSameJointFlight) {
  const Scenario s = with_fleet(testing::ascii_field({"B.....P", "O......", ".......", "P......"}), 2);
  const auto oracle = trained(s);
  OraclePlanner loaded(std::make_shared<const Field>(s), testing::values_of("oracle", "best"), 1);
  loaded.load(oracle->save());
  EXPECT_EQ(loaded.fleet_flight(), oracle->fleet_flight());
  EXPECT_EQ(flown(loaded), flown(*oracle));
  EXPECT_EQ(loaded.exact(), oracle->exact());
}

// A small random field whose fire spreads.
Scenario random_dynamic_field(int trial, Rng& rng) {
  Scenario s = random_field(trial, rng);
  Dynamics d;
  d.every = 1 + static_cast<int>(rng.below(3));
  d.p_burn = 0.2 + 0.6 * static_cast<double>(rng.below(1000)) / 999.0;
  if (trial % 2) {
    d.wind_to = static_cast<Wind>(rng.below(kWindCount));
    d.wind_speed = 1.0 + static_cast<double>(rng.below(8));
  }
  d.seed = rng.below(1000000);
  d.flee = trial % 5 == 0;
  s.dynamics = d;
  return s;
}

TEST(OracleFleet, OnASpreadingFireTheFleetNeverCollidesAndLandsWhereTheLoneOracleDoes) {
  Rng rng(34);
  int more = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Scenario s = random_dynamic_field(trial, rng);
    for (const char* preset : {"best", "replan"}) {
      const int k = 2 + trial % 2;
      SCOPED_TRACE(s.name + " " + preset + " fleet " + std::to_string(k));
      const auto lone = trained(s, preset);
      const auto fleet = trained(with_fleet(s, k), preset);
      // The clairvoyant plan is flown as planned; the plan without foresight, through the way-home
      // shield (SPEC section 11), may be overridden: its plan is what is checked.
      const FleetRecord& r = fleet->fleet_flight();
      if (fleet->clairvoyant()) {
        EXPECT_EQ(flown(*fleet), r);
      }
      EXPECT_FALSE(fleet->exact());
      EXPECT_EQ(r.metrics.fleet.collisions, 0);
      const EpisodeRecord alone = replay(lone->field(), lone->route());
      if (alone.metrics.returned) {
        EXPECT_TRUE(r.metrics.fleet.returned);
        EXPECT_GE(fleet_value(r).visited, lone_visited(*lone));
      }
      more += fleet_value(r).visited > lone_visited(*lone);
    }
  }
  EXPECT_GE(more, 10);
}

}  // namespace
}  // namespace farlab
