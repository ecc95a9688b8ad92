#include "planners/reward_weights.h"

#include <gtest/gtest.h>

#include "planners/ga/genome_flight.h"
#include "planners/qlearning/qlearning_planner.h"
#include "sim/trajectory.h"
#include "tests/planners/builtin_values.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

TEST(RewardWeights, EachWeighsItsPartAndTheLandingStays) {
  RewardWeights w;
  w.weight_hr = 3;
  w.weight_mr = 5;
  w.weight_lr = 7;
  w.weight_collision = 11;
  w.weight_step = 13;
  StepResult visit{.event = StepEvent::Visit, .part = RewardPart::Poi, .reward = 2};
  visit.risk = Risk::High;
  EXPECT_EQ(w.of(visit), 6);
  visit.risk = Risk::Moderate;
  EXPECT_EQ(w.of(visit), 10);
  visit.risk = Risk::Low;
  EXPECT_EQ(w.of(visit), 14);
  EXPECT_EQ(w.of({.event = StepEvent::Collision, .part = RewardPart::Col, .reward = -1}), -11);
  EXPECT_EQ(w.of({.event = StepEvent::Blind, .part = RewardPart::Pow, .reward = -1}), -13);
  EXPECT_EQ(w.of({.event = StepEvent::Hover, .part = RewardPart::Pow, .reward = -1}), -13);
  EXPECT_EQ(w.of({.event = StepEvent::Landed, .part = RewardPart::End, .reward = 4}), 4);
  // The defaults are the paper's reward, bit for bit.
  const StepResult odd{.event = StepEvent::Blind, .part = RewardPart::Pow, .reward = -0.15 / 7};
  EXPECT_EQ(RewardWeights{}.of(odd), odd.reward);
}

// The PoIs a flight visits, in order.
std::vector<int> visits(const Field& field, const std::vector<Action>& flight) {
  std::vector<int> out;
  EpisodeState s = start_episode(field);
  for (Action a : flight) {
    if (s.done()) break;
    if (const StepResult r = step(field, s, a); r.poi >= 0) out.push_back(r.poi);
  }
  return out;
}

TEST(RewardWeights, TheHighRiskWeightDecidesWhetherQLearningGoesRoundForTheHrFirst) {
  // oracle_return_test's field: P0 LR on the straight way to P1, HR next to the fire. The paper's
  // reward pays going round the LR for the HR first (2 more for 2 more steps); with the HR
  // weighed 0 the learner takes the LR on the way, two steps shorter; weighed 100, the HR first.
  const auto field = std::make_shared<const Field>(testing::ascii_field({"B.P..PF", "......."}));
  const auto learnt = [&](const char* weight_hr) {
    PlannerValues values = testing::values_of("qlearning", "tuned");
    values.set("weight_hr", weight_hr);
    QLearningPlanner q(field, values, 1);
    q.train({3000, 0}, {}, {});
    return greedy_actions(q);
  };
  const std::vector<Action> paper = learnt("1"), none = learnt("0"), heavy = learnt("100");
  EXPECT_EQ(visits(*field, paper), (std::vector<int>{1, 0}));
  EXPECT_EQ(visits(*field, none), (std::vector<int>{0, 1}));
  EXPECT_EQ(visits(*field, heavy), (std::vector<int>{1, 0}));
  // The environment's return stays Eqs. 10-14's: the unweighted flight earns more.
  const double r_pow = 0.15 / 14;
  EXPECT_NEAR(replay(*field, paper).metrics.reward, 2 + 0.5 + 4 - 10 * r_pow, 1e-9);
  EXPECT_NEAR(replay(*field, none).metrics.reward, 0.5 + 0 + 4 - 8 * r_pow, 1e-9);
}

TEST(RewardWeights, GaSumsItsFitnessUnderThem) {
  // E visits the LR PoI (0.5), W flies back blind (-0.15 / 6), L lands (2 x 1).
  const Field f(testing::ascii_field({"BP.", "..."}));
  const HomePolicy home(f);
  const ActionMask mask(f, true);
  RewardWeights w;
  w.weight_lr = 3;
  w.weight_step = 10;
  const std::vector<Gene> genes = {1, 3, 4};
  EXPECT_DOUBLE_EQ(genome_fitness({&f, &mask, &home, &w}, genes), 3 * 0.5 - 10 * 0.15 / 6 + 2);
  const RewardWeights paper;
  EXPECT_DOUBLE_EQ(genome_fitness({&f, &mask, &home, &paper}, genes), 0.5 - 0.15 / 6 + 2);
}

}  // namespace
}  // namespace farlab
