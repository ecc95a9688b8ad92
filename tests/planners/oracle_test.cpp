#include "planners/oracle/oracle_planner.h"

#include <gtest/gtest.h>

#include "planners/oracle/exact_route.h"
#include "planners/oracle/heuristic_route.h"
#include "sim/generation.h"
#include "sim/trajectory.h"
#include "tests/planners/brute_force.h"
#include "tests/planners/builtin_values.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

Metrics oracle_metrics(const Scenario& s, std::string_view preset = "best", OraclePlanner** out = nullptr) {
  static std::unique_ptr<OraclePlanner> keep;
  keep = std::make_unique<OraclePlanner>(std::make_shared<const Field>(s), testing::values_of("oracle", preset), 1);
  keep->train({}, {}, {});
  if (out) *out = keep.get();
  return replay(keep->field(), greedy_actions(*keep)).metrics;
}

TEST(Oracle, EqualsBruteForceOnSmallRandomFields) {
  Rng rng(2024);
  int partial = 0;  // fields where the battery leaves some PoI out
  for (int trial = 0; trial < 200; ++trial) {
    GenerationRequest r;
    r.width = 3 + static_cast<int>(rng.below(4));
    r.height = 3 + static_cast<int>(rng.below(3));
    const int cells = r.width * r.height - 1;
    r.counts.pois = 1 + static_cast<int>(rng.below(std::min(8, cells / 2)));
    r.counts.fires = static_cast<int>(rng.below(3));
    r.counts.obstacles = static_cast<int>(rng.below(3));
    r.seed = trial;
    // A tight battery on some fields, so that coverage, not only length, is at stake.
    if (trial % 2) r.params.CE = 0.055 * (6 + static_cast<double>(rng.below(20)));
    const Scenario s = generate_scenario(r);
    SCOPED_TRACE(s.name + " CE " + std::to_string(s.params.CE));
    const Field field(s);
    const testing::BruteForceBest best = testing::brute_force_best(field);
    const Metrics m = oracle_metrics(s);
    EXPECT_TRUE(m.returned);
    EXPECT_EQ(m.collisions, 0);
    EXPECT_EQ(static_cast<int>(std::lround(m.coverage * field.poi_count())), best.visited);
    EXPECT_EQ(m.steps, best.steps);
    partial += best.visited < field.poi_count();
  }
  EXPECT_GE(partial, 20);
}

TEST(Oracle, HeuristicNeverBeatsExactAndStaysClose) {
  int total_exact = 0, total_heuristic = 0, worse = 0;
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    GenerationRequest r;
    r.width = r.height = 10;
    r.counts = {12 + static_cast<int>(seed % 9), 6, 3};
    r.seed = seed;
    r.params.CE = 3.0;  // about 54 steps: not every PoI fits
    const Field field(generate_scenario(r));
    const RouteProblem problem(field);
    const Route exact = exact_route(problem, false);
    Rng rng(seed);
    const Route heuristic = heuristic_route(problem, false, 300, rng);
    EXPECT_FALSE(heuristic.better_than(exact)) << seed;
    total_exact += static_cast<int>(exact.order.size());
    total_heuristic += static_cast<int>(heuristic.order.size());
    worse += exact.better_than(heuristic);
  }
  // The stated margin: within 3% of the exact coverage in total over these fields.
  EXPECT_GE(total_heuristic, 0.97 * total_exact);
  RecordProperty("heuristic_worse_fields", worse);
}

TEST(Oracle, PriorityFirstTakesEveryHighRiskBeforeAnyOther) {
  // Fire at (4, 0): (3, 0) is HR; (0, 2) and (1, 2) are LR and lie on the way.
  const Scenario s = testing::ascii_field({"B..PF", ".....", "PP..."});
  OraclePlanner* oracle = nullptr;
  oracle_metrics(s, "priority", &oracle);
  const EpisodeRecord r = replay(oracle->field(), oracle->route());
  const Field& f = oracle->field();
  const int high = f.poi_at(f.index({3, 0}));
  for (int k = 0; k < f.poi_count(); ++k)
    if (k != high) {
      EXPECT_GT(r.rescue_step[k], r.rescue_step[high]);
    }
  EXPECT_TRUE(r.metrics.returned);
  EXPECT_DOUBLE_EQ(r.metrics.coverage, 1.0);
}

TEST(Oracle, ExactFlagFollowsTheLimit) {
  const Scenario s = generate_preset_scenario(*find_preset("forest10"), {32, 16, 8}, 1);
  OraclePlanner* oracle = nullptr;
  const Metrics m = oracle_metrics(s, "best", &oracle);
  EXPECT_FALSE(oracle->exact());
  EXPECT_TRUE(m.returned);
  EXPECT_EQ(m.collisions, 0);
  oracle_metrics(generate_preset_scenario(*find_preset("forest10"), {16, 8, 4}, 1), "best", &oracle);
  EXPECT_TRUE(oracle->exact());
}

TEST(Oracle, SaveLoadGivesTheSameFlight) {
  const Scenario s = generate_preset_scenario(*find_preset("forest8"), {8, 4, 2}, 5);
  OraclePlanner* oracle = nullptr;
  oracle_metrics(s, "best", &oracle);
  OraclePlanner copy(std::make_shared<const Field>(s), testing::values_of("oracle", "best"), 9);
  copy.load(oracle->save());
  EXPECT_EQ(greedy_actions(copy), greedy_actions(*oracle));
  EXPECT_EQ(copy.exact(), oracle->exact());
}

TEST(Oracle, OffRouteItStillFliesHomeSafely) {
  const Scenario s = generate_preset_scenario(*find_preset("forest8"), {8, 4, 2}, 5);
  OraclePlanner* oracle = nullptr;
  oracle_metrics(s, "best", &oracle);
  const Field& f = oracle->field();
  EpisodeState state = start_episode(f);
  // Knock it off the plan with a first move of our own, then let it fly.
  for (Action a : {Action::South, Action::East})
    if (step(f, state, a).event != StepEvent::Collision) break;
  while (!state.done()) step(f, state, oracle->act(Present(f, state)));
  EXPECT_EQ(state.end, EpisodeEnd::Landed);
  EXPECT_LE(state.collisions, 1);
}

}  // namespace
}  // namespace farlab
