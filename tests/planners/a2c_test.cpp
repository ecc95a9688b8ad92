#include "planners/a2c/a2c_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planners/a2c/masked_softmax.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/planner_checks.h"
#include "tests/planners/small_field.h"

namespace farlab {
namespace {

testing::MakePlanner make_a2c() {
  return [](std::uint64_t seed) {
    return std::make_unique<A2cPlanner>(testing::small_learning_field(), testing::values_of("a2c", "tuned"), seed);
  };
}

TEST(A2c, LearnsTheSmallFieldToFullCoverageAndReturns) {
  // 1500 episodes solve this field for each of seeds 1-6 (1000 episodes: 4 of 6); under 1 s.
  A2cPlanner p(testing::small_learning_field(), testing::values_of("a2c", "tuned"), 1);
  p.train({1500, 0}, {}, {});
  const Metrics m = testing::greedy_metrics(p);
  EXPECT_EQ(m.coverage, 1.0);
  EXPECT_EQ(m.safety, 1.0);
  EXPECT_TRUE(m.returned);
  EXPECT_EQ(p.records().size(), 1500u);
  for (const TrainingRecord& r : p.records()) EXPECT_TRUE(std::isfinite(r.extra[1]));  // critic loss
}

TEST(A2c, DeterministicForASeedAndRoundTripsThroughJson) {
  testing::expect_deterministic_and_round_trip(make_a2c(), 40);
}

TEST(A2c, HonoursBudgetsProgressAndStop) { testing::expect_budget_progress_and_stop(make_a2c()); }

TEST(A2c, PaperPresetIsEquations20And21AsWritten) {
  EXPECT_EQ(testing::builtin_registry().at("a2c").presets.front().name, "tuned");
  A2cPlanner paper(testing::small_learning_field(), testing::values_of("a2c", "paper"), 1);
  EXPECT_EQ(paper.params().n_steps, 1);  // delta_t = r + gamma V(s') - V(s)
  EXPECT_EQ(paper.params().environments, 1);
  EXPECT_EQ(paper.params().entropy_coef, 0.0);
  EXPECT_EQ(paper.params().actor_learning_rate, 0.6);
}

TEST(MaskedSoftmax, GivesMaskedActionsNoProbability) {
  const float logits[kActionCount] = {1.0f, 2.0f, 3.0f, 100.0f, 0.0f};
  const std::uint8_t allowed = 0b10111;  // all but West
  const MaskedSoftmax pi(logits, allowed);
  EXPECT_EQ(pi.probability[3], 0.0f);
  float sum = 0;
  for (float p : pi.probability) sum += p;
  EXPECT_NEAR(sum, 1.0f, 1e-6f);
  const double z = std::exp(1.0) + std::exp(2.0) + std::exp(3.0) + 1.0;
  EXPECT_NEAR(pi.probability[2], std::exp(3.0) / z, 1e-6);
  EXPECT_NEAR(pi.log_probability[0], 1.0 - std::log(z), 1e-5);
  double h = 0;
  for (int a : {0, 1, 2, 4}) h -= pi.probability[a] * std::log(pi.probability[a]);
  EXPECT_NEAR(pi.entropy, h, 1e-5);
  EXPECT_EQ(best_allowed(logits, allowed), Action::South);
}

}  // namespace
}  // namespace farlab
