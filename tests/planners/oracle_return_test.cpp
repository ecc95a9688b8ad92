#include <gtest/gtest.h>

#include "planners/oracle/oracle_planner.h"
#include "sim/generation.h"
#include "sim/random.h"
#include "sim/trajectory.h"
#include "tests/planners/brute_force.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/small_field.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

// The oracle of `preset` trained on `field`, and its greedy flight's metrics.
struct Flown {
  std::unique_ptr<OraclePlanner> oracle;
  Metrics metrics;
};

Flown oracle_flight(std::shared_ptr<const Field> field, const PlannerValues& values) {
  Flown out;
  out.oracle = std::make_unique<OraclePlanner>(std::move(field), values, 1);
  out.oracle->train({}, {}, {});
  out.metrics = replay(out.oracle->field(), greedy_actions(*out.oracle)).metrics;
  return out;
}

Flown oracle_flight(std::shared_ptr<const Field> field, std::string_view preset) {
  return oracle_flight(std::move(field), testing::values_of("oracle", preset));
}

TEST(OracleReturn, TakesTheHighRiskPoiOutOfTheWayFirst) {
  // Fire at (6, 0): P(5, 0) is HR, P(2, 0) LR and on the straight way to it. Most PoIs in the
  // fewest steps: the LR on the way (2 moves), the HR (3) and home (5), the HR paid
  // 2 N_LR = 0. The best return goes round the LR by the lower row (7), visits the HR while the
  // LR still waits (paid 2 * 1), then the LR (3) and home (2): two moves more, 2 more reward.
  const auto field = std::make_shared<const Field>(testing::ascii_field({"B.P..PF", "......."}));
  ASSERT_EQ(field->pois()[0].risk, Risk::Low);
  ASSERT_EQ(field->pois()[1].risk, Risk::High);
  const Flown best = oracle_flight(field, "best"), most = oracle_flight(field, "return");
  const double r_pow = 0.15 / 14;
  EXPECT_NEAR(best.metrics.reward, 0.5 + 0 + 2 * 2 - 8 * r_pow, 1e-9);
  EXPECT_NEAR(most.metrics.reward, 2 + 0.5 + 2 * 2 - 10 * r_pow, 1e-9);
  EXPECT_EQ(most.oracle->route().size(), 13u);
  EXPECT_TRUE(most.oracle->exact());
  EXPECT_NEAR(most.metrics.reward, testing::brute_force_best_return(*field), 1e-9);
}

TEST(OracleReturn, SmallLearningFieldAsItsCommentSays) {
  // small_field.h: 10.434, both HR first while the LR PoI still doubles them, 15 steps.
  const Flown most = oracle_flight(testing::small_learning_field(), "return");
  EXPECT_NEAR(most.metrics.reward, 10.434, 5e-4);
  EXPECT_EQ(most.metrics.steps, 15);
  EXPECT_TRUE(most.oracle->exact());
}

TEST(OracleReturn, EqualsBruteForceOnSmallRandomFields) {
  Rng rng(2026);
  int partial = 0, differs = 0, proven = 0;
  for (int trial = 0; trial < 120; ++trial) {
    GenerationRequest r;
    r.width = 3 + static_cast<int>(rng.below(4));
    r.height = 3 + static_cast<int>(rng.below(3));
    const int cells = r.width * r.height - 1;
    r.counts.pois = 1 + static_cast<int>(rng.below(std::min(7, cells / 2)));
    r.counts.fires = static_cast<int>(rng.below(3));
    r.counts.obstacles = static_cast<int>(rng.below(3));
    r.seed = trial;
    // A tight battery on some fields, so that which PoIs fit is at stake, and the battery of a
    // longer order.
    if (trial % 2) r.params.CE = 0.055 * (6 + static_cast<double>(rng.below(20)));
    const auto field = std::make_shared<const Field>(generate_scenario(r));
    SCOPED_TRACE(field->scenario().name + " CE " + std::to_string(field->params().CE));
    const double brute = testing::brute_force_best_return(*field);
    const Flown most = oracle_flight(field, "return"), best = oracle_flight(field, "best");
    EXPECT_TRUE(most.metrics.returned);
    EXPECT_GE(most.metrics.reward, best.metrics.reward - 1e-9);
    // Proven best unless a leg had to cross a PoI not yet visited: then no better than the brute force.
    if (most.oracle->exact())
      EXPECT_NEAR(most.metrics.reward, brute, 1e-9);
    else
      EXPECT_LE(most.metrics.reward, brute + 1e-9);
    proven += most.oracle->exact();
    partial += most.metrics.coverage < 1;
    differs += most.metrics.reward > best.metrics.reward + 1e-9;
  }
  EXPECT_EQ(proven, 120);
  EXPECT_GE(partial, 10);
  EXPECT_GE(differs, 10);
}

TEST(OracleReturn, OnSpreadingFireItFliesTheTimedRoutesOfBestUnproven) {
  GenerationRequest r;
  r.width = r.height = 6;
  r.counts = {5, 2, 1};
  r.seed = 2;
  Scenario s = generate_scenario(r);
  s.dynamics = Dynamics{.every = 5, .p_burn = 0.3, .seed = 1};
  const auto field = std::make_shared<const Field>(s);
  const Flown best = oracle_flight(field, "best"), most = oracle_flight(field, "return");
  EXPECT_EQ(most.oracle->route(), best.oracle->route());
  EXPECT_TRUE(best.oracle->exact());
  EXPECT_FALSE(most.oracle->exact());
}

TEST(OracleReturn, HeuristicNeverBeatsExactAndStaysClose) {
  double total_exact = 0, total_heuristic = 0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    GenerationRequest r;
    r.width = r.height = 10;
    r.counts = {10 + static_cast<int>(seed % 5), 6, 3};
    r.seed = seed;
    r.params.CE = 3.0;  // about 54 steps: not every PoI fits
    const auto field = std::make_shared<const Field>(generate_scenario(r));
    PlannerValues beyond = testing::values_of("oracle", "return");
    beyond.set("exact_limit", "0");
    beyond.set("restarts", "30");
    const Flown exact = oracle_flight(field, testing::values_of("oracle", "return"));
    const Flown heuristic = oracle_flight(field, beyond);
    ASSERT_TRUE(exact.oracle->exact()) << seed;
    EXPECT_FALSE(heuristic.oracle->exact());
    EXPECT_TRUE(heuristic.metrics.returned);
    EXPECT_LE(heuristic.metrics.reward, exact.metrics.reward + 1e-9) << seed;
    total_exact += exact.metrics.reward;
    total_heuristic += heuristic.metrics.reward;
  }
  EXPECT_GE(total_heuristic, 0.99 * total_exact);
}

TEST(OracleReturn, NoOtherPlannerEarnsMore) {
  // A generated 6x6 field where tuned Q-learning and DDQN's dynamic preset earn exactly the best
  // return, 24.942 (the oracle's best: 12.942).
  GenerationRequest r;
  r.width = r.height = 6;
  r.counts = {6, 3, 2};
  r.seed = 3;
  const auto field = std::make_shared<const Field>(generate_scenario(r));
  const Flown most = oracle_flight(field, "return");
  EXPECT_NEAR(most.metrics.reward, 24.942, 5e-4);
  for (const PlannerInfo& info : testing::builtin_registry().all())
    for (const PlannerPreset& preset : info.presets) {
      SCOPED_TRACE(info.name + " " + preset.name);
      auto planner = testing::builtin_registry().make(field, info.values(preset.name), r.seed);
      // Small budgets (DDQN's paper preset is slow): the learners need not reach it here, only never pass it.
      const int budget = info.name == "qlearning" ? 20000 : info.name == "ga" ? 30 : info.name == "ddqn" ? 20 : 100;
      planner->train({budget, 0}, {}, {});
      EXPECT_LE(testing::greedy_metrics(*planner).reward, most.metrics.reward + 1e-9);
    }
}

}  // namespace
}  // namespace farlab
