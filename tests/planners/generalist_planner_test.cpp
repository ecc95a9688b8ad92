#include <gtest/gtest.h>

#include "planners/generalist/generalist_planner.h"
#include "planners/oracle/oracle_planner.h"
#include "sim/generation.h"
#include "sim/trajectory.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/dynamic_forest8.h"

namespace farlab {
namespace {

using testing::values_of;

std::shared_ptr<const Field> forest8(int pois, std::uint64_t seed) {
  const Preset& preset = *find_preset("forest8");
  return std::make_shared<const Field>(generate_preset_scenario(preset, *find_configuration(preset, pois), seed));
}

// On Forest8 fields of the evaluation's seeds, which training never draws: every PoI the oracle
// rescues, and home.
TEST(GeneralistPlanner, RescuesWhatTheOracleRescuesOnUnseenFieldsAndLands) {
  for (std::uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE(seed);
    const auto field = forest8(8, seed);
    const GeneralistPlanner generalist(field, values_of("generalist"), 1);
    OraclePlanner oracle(field, values_of("oracle"), 1);
    oracle.train({}, {}, {});
    const Metrics g = replay(*field, greedy_actions(generalist)).metrics;
    const Metrics o = replay(*field, greedy_actions(oracle)).metrics;
    EXPECT_TRUE(g.returned);
    EXPECT_EQ(g.coverage, o.coverage);
    EXPECT_LE(g.energy, o.energy);  // EC, the battery left: the oracle flies the fewest steps that rescue as many
  }
}

// Nothing to train: the planner flies as soon as it is made, and training leaves its flight as it is.
TEST(GeneralistPlanner, FliesWithoutTraining) {
  const auto field = forest8(16, 4);
  GeneralistPlanner planner(field, values_of("generalist"), 1);
  const std::vector<Action> untrained = greedy_actions(planner);
  EXPECT_TRUE(replay(*field, untrained).metrics.returned);
  planner.train({0, 0}, {}, {});
  EXPECT_EQ(greedy_actions(planner), untrained);
  EXPECT_EQ(planner.records().size(), 1u);
}

// A wider beam flies no worse than the model's greedy route, by the oracle's order.
TEST(GeneralistPlanner, TheBeamFliesNoWorseThanGreedy) {
  for (std::uint64_t seed : {5, 6}) {
    const auto field = forest8(16, seed);
    const GeneralistPlanner beam(field, values_of("generalist"), 1);
    const GeneralistPlanner greedy(field, values_of("generalist", "greedy"), 1);
    const EpisodeState start = start_episode(*field);
    EXPECT_FALSE(greedy.plan(Present(*field, start)).better_than(beam.plan(Present(*field, start)))) << seed;
  }
}

// On a spreading fire it plans from every present, guarded by the way-home shield: it lands.
TEST(GeneralistPlanner, LandsOnSpreadingFire) {
  for (std::uint64_t seed : {1, 2}) {
    const auto field = testing::forest8_fire(8, seed);
    const GeneralistPlanner planner(field, values_of("generalist"), 1);
    EXPECT_TRUE(greedy_episode(planner).metrics.returned) << seed;
  }
}

}  // namespace
}  // namespace farlab
