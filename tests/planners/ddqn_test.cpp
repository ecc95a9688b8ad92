#include "planners/ddqn/ddqn_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planners/registry.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/planner_checks.h"
#include "tests/planners/small_field.h"

namespace farlab {
namespace {

testing::MakePlanner make_ddqn(std::string_view preset = "tuned") {
  return [preset](std::uint64_t seed) {
    return std::make_unique<DdqnPlanner>(testing::small_learning_field(), testing::values_of("ddqn", preset), seed);
  };
}

TEST(Ddqn, LearnsTheSmallFieldToFullCoverageAndReturns) {
  // 70 episodes solve this field for each of seeds 1-6 (50 episodes: 5 of 6); about 1 s.
  DdqnPlanner p(testing::small_learning_field(), testing::values_of("ddqn", "tuned"), 2);
  p.train({70, 0}, {}, {});
  const Metrics m = testing::greedy_metrics(p);
  EXPECT_EQ(m.coverage, 1.0);
  EXPECT_EQ(m.safety, 1.0);
  EXPECT_TRUE(m.returned);
  EXPECT_EQ(p.records().size(), 70u);
  for (const TrainingRecord& r : p.records()) {
    if (!std::isnan(r.extra[0])) {
      EXPECT_TRUE(std::isfinite(r.extra[0]));  // the loss, once learning began
    }
  }
}

TEST(Ddqn, DeterministicForASeedAndRoundTripsThroughJson) {
  testing::expect_deterministic_and_round_trip(make_ddqn(), 15);
}

TEST(Ddqn, HonoursBudgetsProgressAndStop) { testing::expect_budget_progress_and_stop(make_ddqn()); }

TEST(Ddqn, PresetsAreTunedFirstThenPaperWithTableV) {
  EXPECT_EQ(testing::builtin_registry().at("ddqn").presets.front().name, "tuned");
  DdqnPlanner paper(testing::small_learning_field(), testing::values_of("ddqn", "paper"), 1);
  EXPECT_EQ(paper.params().learning_rate, 0.6);
  EXPECT_EQ(paper.params().batch_size, 512);
  EXPECT_EQ(paper.params().memory_capacity, 5000);
  EXPECT_EQ(paper.params().epsilon_start, 1.0);
  EXPECT_EQ(paper.params().epsilon_min, 0.005);
  EXPECT_EQ(paper.params().target_update_steps, 0);  // per episode
  EXPECT_EQ(paper.params().huber_delta, 0.0);        // Eq. 18's squared error
}

TEST(Ddqn, ValuesShapeThePlannerAndTheRegistryMakesIt) {
  PlannerValues values = testing::values_of("ddqn");
  values.set("hidden_units", "8");
  values.set("target_update_steps", "10");
  auto p = testing::builtin_registry().make(testing::small_learning_field(), values, 3);
  // tuned: the battery and the 24 action features (planners/network_input.h), not the planes.
  EXPECT_EQ(p->save()["online"]["sizes"], nlohmann::json({1 + 24, 8, 8, 5}));
  p->train({3, 0}, {}, {});
  EXPECT_EQ(p->save()["online"]["sizes"], nlohmann::json({1 + 24, 8, 8, 5}));
  EXPECT_EQ(p->values(), values);
  // A planner saved with other values does not load, nor one whose networks do not fit.
  auto q = testing::builtin_registry().make(testing::small_learning_field(), values, 3);
  nlohmann::json other = p->save();
  other["parameters"]["hidden_units"] = 16;
  EXPECT_THROW(q->load(other), std::invalid_argument);
  nlohmann::json misfit = p->save();
  misfit["policy"] = testing::builtin_registry().make("ddqn", testing::small_learning_field(), 3)->save()["policy"];
  EXPECT_THROW(q->load(misfit), std::invalid_argument);
}

}  // namespace
}  // namespace farlab
