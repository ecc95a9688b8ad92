#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "planners/mpc/mpc_planner.h"
#include "planners/oracle/oracle_planner.h"
#include "sim/fire_realisation.h"
#include "sim/generation.h"
#include "sim/trajectory.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/dynamic_forest8.h"
#include "tests/planners/small_field.h"

namespace farlab {
namespace {

using testing::values_of;

// The present of `state` on `world` as a planner without foresight may see it, comparable.
struct SeenPresent {
  EpisodeState state;
  std::vector<int> burning;
  friend bool operator==(const SeenPresent&, const SeenPresent&) = default;
};

SeenPresent seen(const Field& world, const EpisodeState& state) {
  const Present present(world, state);
  SeenPresent out{state, {present.burning_cells().begin(), present.burning_cells().end()}};
  std::sort(out.burning.begin(), out.burning.end());
  return out;
}

// SPEC section 11's test of a planner without foresight: flown on two realisations of one field,
// mpc takes the same actions up to the first step whose present differs.
TEST(Mpc, TakesTheSameActionsUntilThePresentDiffers) {
  int steps_compared = 0, fields_that_differ = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const auto field = testing::forest8_fire(seed % 2 ? 8 : 4, seed);
    const MpcPlanner mpc(field, values_of("mpc"), seed);
    const Field a = fire_realisation(*field, seed + 100), b = fire_realisation(*field, seed + 200);
    const EpisodeRecord on_a = greedy_episode(mpc, a), on_b = greedy_episode(mpc, b);
    std::size_t step = 0;
    for (; step < on_a.actions.size() && step < on_b.actions.size(); ++step) {
      if (!(seen(a, on_a.states[step]) == seen(b, on_b.states[step]))) break;
      ASSERT_EQ(on_a.actions[step], on_b.actions[step]) << "field " << seed << " step " << step;
      ++steps_compared;
    }
    if (step < on_a.actions.size() && step < on_b.actions.size()) ++fields_that_differ;
  }
  // The test means something: steps in common (the presents are one until the first tick, after
  // step 5, unless the flight lands first), and fires that do part the flights.
  EXPECT_GT(steps_compared, 12 * 3);
  EXPECT_GT(fields_that_differ, 6);
}

// On small spreading fields it lands, never flies into the fire and rescues at least half of
// what the clairvoyant ceiling rescues on the same realisations.
TEST(Mpc, LandsAndRescuesOnSmallSpreadingFields) {
  double rescued = 0, ceiling = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto field = testing::forest8_fire(4, seed);
    const MpcPlanner mpc(field, values_of("mpc"), 1);
    for (int k = 0; k <= 2; ++k) {
      const auto world = std::make_shared<const Field>(fire_realisation(*field, field->scenario().dynamics->seed + k));
      const Metrics m = greedy_episode(mpc, *world).metrics;
      EXPECT_TRUE(m.returned) << "field " << seed << " realisation " << k;
      EXPECT_EQ(m.collisions, 0) << "field " << seed << " realisation " << k;
      OraclePlanner clairvoyant(world, values_of("oracle"), 1);
      clairvoyant.train({}, {}, {});
      rescued += m.coverage;
      ceiling += testing::greedy_metrics(clairvoyant).coverage;
    }
  }
  EXPECT_GT(rescued, 0.0);
  EXPECT_GE(rescued, ceiling / 2) << "ceiling " << ceiling;
}

TEST(Mpc, SameSeedSameFlight) {
  const auto field = testing::forest8_fire(8, 3);
  const MpcPlanner a(field, values_of("mpc"), 5), b(field, values_of("mpc"), 5);
  const Field world = fire_realisation(*field, 77);
  EXPECT_EQ(greedy_episode(a, world).actions, greedy_episode(b, world).actions);
}

// The route chosen is a decision about its first leg: flown to its first PoI at the earliest and
// then home, on every member it was judged on, it lands in at least 1 - risk of them.
TEST(Mpc, ChosenRouteLandsInEnoughMembers) {
  constexpr double kRisk = 0.01;
  int judged = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto field = testing::forest8_fire(seed % 2 ? 8 : 16, seed);
    const MpcPlanner mpc(field, values_of("mpc"), seed);
    const Field world = fire_realisation(*field, seed + 50);
    const EpisodeRecord flown = greedy_episode(mpc, world);
    for (std::size_t step = 0; step < flown.states.size(); step += 3) {
      const Present present(world, flown.states[step]);
      const Forecast future = mpc.forecast(present);
      const MemberProblems members(present, future);
      const RouteChoice choice = mpc.choose_route(present, future, members);
      if (!choice.lands_enough || choice.order.empty()) continue;
      int landed = 0;
      for (int m = 0; m < members.size(); ++m) {
        const TimedProblem& p = members.problem(m);
        std::vector<int> arrival;
        p.earliest(p.start().cell, p.start().steps, PoiSet{}, arrival);
        const int first = choice.order.front();
        if (arrival[first] < 0) {
          landed += arrival[field->base_index()] >= 0 && p.lands(arrival[field->base_index()], 0);
          continue;
        }
        PoiSet routed;
        routed.insert(members.candidate_at(m, first));
        p.earliest(first, arrival[first], routed, arrival);
        landed += arrival[field->base_index()] >= 0 && p.lands(arrival[field->base_index()], 1);
      }
      EXPECT_GE(landed, members.size() - members_allowed_to_fail(members.size(), kRisk))
          << "field " << seed << " step " << step;
      ++judged;
    }
  }
  EXPECT_GT(judged, 6);
}

// With nothing to forecast the route is the oracle's: as many PoIs, and home as soon.
TEST(Mpc, FliesTheOraclesRouteOnAStaticField) {
  std::vector<std::shared_ptr<const Field>> fields = {testing::small_learning_field()};
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Preset& preset = *find_preset("forest8");
    fields.push_back(std::make_shared<const Field>(generate_preset_scenario(preset, preset.configurations[1], seed)));
  }
  for (const auto& field : fields) {
    OraclePlanner oracle(field, values_of("oracle"), 1);
    oracle.train({}, {}, {});
    const MpcPlanner mpc(field, values_of("mpc"), 1);
    const Metrics best = testing::greedy_metrics(oracle), flown = testing::greedy_metrics(mpc);
    EXPECT_TRUE(flown.returned);
    EXPECT_EQ(flown.coverage, best.coverage) << field->scenario().name;
    EXPECT_EQ(flown.steps, best.steps) << field->scenario().name;
    EXPECT_EQ(flown.collisions, 0);
  }
}

}  // namespace
}  // namespace farlab
