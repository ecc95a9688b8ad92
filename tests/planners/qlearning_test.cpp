#include "planners/qlearning/qlearning_planner.h"

#include <gtest/gtest.h>

#include "sim/generation.h"
#include "sim/trajectory.h"
#include "tests/planners/brute_force.h"
#include "tests/planners/builtin_values.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

std::string letters(const std::vector<Action>& actions) {
  std::string out;
  for (Action a : actions) out += action_letter(a);
  return out;
}

TEST(QLearning, PaperPresetIsTableIII) {
  const QLearningParams p = qlearning_parameters().params(testing::values_of("qlearning", "paper"));
  EXPECT_EQ(p.learning_rate, 0.001);
  EXPECT_EQ(p.discount, 0.97);
  EXPECT_EQ(p.epsilon_start, 1.0);
  EXPECT_EQ(p.epsilon_min, 0.001);
  EXPECT_EQ(p.epsilon_decay, 0.9996);
  EXPECT_FALSE(p.mask_useless);
  EXPECT_EQ(p.guide, 0.0);
}

// The row beside tuned in a table that tells learning from search: tuned, less the route search.
TEST(QLearning, TunedNoPolishIsTunedWithoutTheRouteSearch) {
  const PlannerValues tuned = testing::values_of("qlearning", "tuned");
  const PlannerValues learnt = testing::values_of("qlearning", "tuned-no-polish");
  EXPECT_TRUE(std::get<bool>(tuned.value("polish")));
  EXPECT_FALSE(std::get<bool>(learnt.value("polish")));
  for (std::size_t i = 0; i < tuned.spec().size(); ++i) {
    const std::string& name = tuned.spec()[i].name;
    if (name.rfind("polish", 0) != 0) {
      EXPECT_EQ(learnt.values()[i], tuned.values()[i]) << name;
    }
  }
}

TEST(QLearning, EpsilonDecaysPerEpisodeByEq1) {
  QLearningPlanner q(std::make_shared<const Field>(testing::ascii_field({"B.P", "..."})),
                     testing::values_of("qlearning", "paper"), 1);
  q.train({10, 0}, {}, {});
  EXPECT_DOUBLE_EQ(q.records()[0].epsilon, 1.0);
  EXPECT_DOUBLE_EQ(q.records()[9].epsilon, std::pow(0.9996, 9));
}

// On fields without fire every PoI is LR and worth the same, so the reward is best for the
// route brute force finds: the most PoIs that still land, in the fewest steps.
TEST(QLearning, TunedReachesTheOptimalRouteOnTinyFields) {
  const std::vector<std::vector<std::string>> fields = {
      {"B.P", ".O.", "P.P"},
      {"B..P", ".OO.", "P..P", "...O"},
      {"BP...", "O.OO.", "P...P", ".O.P."},
      {"B.O.P", "..O..", "P...P"},
  };
  for (const auto& rows : fields) {
    {
      const auto field = std::make_shared<const Field>(testing::ascii_field(rows));
      SCOPED_TRACE(rows.front());
      PlannerValues values = testing::values_of("qlearning", "tuned");
      values.set("epsilon_decay", "0.999");
      QLearningPlanner q(field, values, 3);
      q.train({6000, 0}, {}, {});
      const Metrics m = replay(*field, greedy_actions(q)).metrics;
      const testing::BruteForceBest best = testing::brute_force_best(*field);
      EXPECT_TRUE(m.returned);
      EXPECT_EQ(static_cast<int>(std::lround(m.coverage * field->poi_count())), best.visited);
      EXPECT_EQ(m.steps, best.steps);
    }
  }
}

TEST(QLearning, GoldenTrajectory) {
  // Pinned once: any change to exploration, updates or the generator shows here (the table's
  // own flight: polish, which flies another, is pinned in route_polish_test.cpp).
  const auto field = std::make_shared<const Field>(generate_preset_scenario(*find_preset("forest8"), {8, 4, 2}, 3));
  PlannerValues values = testing::values_of("qlearning", "tuned");
  values.set("polish", "false");
  QLearningPlanner q(field, values, 1);
  q.train({20000, 0}, {}, {});
  EXPECT_EQ(letters(greedy_actions(q)), "SEEESESWSWSWSWSNNEENNNEEEEENNWWWWWWWL");
  EXPECT_EQ(q.table().size(), 6418);
}

TEST(QLearning, MaskedPlannerNeverCollides) {
  const auto field = std::make_shared<const Field>(generate_preset_scenario(*find_preset("forest8"), {16, 8, 4}, 2));
  QLearningPlanner q(field, testing::values_of("qlearning", "tuned"), 1);
  q.train({2000, 0}, {}, {});
  for (const TrainingRecord& r : q.records()) EXPECT_EQ(r.collisions, 0);
}

}  // namespace
}  // namespace farlab
