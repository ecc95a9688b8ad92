#include <gtest/gtest.h>

#include <cmath>

#include "tests/planners/builtin_values.h"
#include "tests/planners/small_field.h"

namespace farlab {
namespace {

// Pinned once (and the same from main's farlab-headless train on this field, seed and budget),
// on any x86-64 machine (docs/reliability.md; re-pinned when Adam's sqrt became exact):
// any change to a learner's exploration, updates, networks or generator shows here, in the
// greedy flight's metrics and in training records early, midway and last.
struct Golden {
  double coverage, safety, energy;
  int steps;
  double reward;
};

std::unique_ptr<Planner> trained(const std::string& name, int episodes) {
  auto p = testing::builtin_registry().make(name, testing::small_learning_field(), 7);
  p->train({episodes, 0}, {}, {});
  return p;
}

void expect_metrics(const Planner& p, const Golden& g) {
  const Metrics m = testing::greedy_metrics(p);
  EXPECT_EQ(m.coverage, g.coverage);
  EXPECT_EQ(m.safety, g.safety);
  EXPECT_EQ(m.energy, g.energy);
  EXPECT_EQ(m.steps, g.steps);
  EXPECT_EQ(m.reward, g.reward);
}

TEST(Golden, Ddqn) {
  const auto p = trained("ddqn", 20);
  expect_metrics(*p, {1, 1, 0.91420000000000012, 15, 6.4340000000000002});
  ASSERT_EQ(p->records().size(), 20u);
  const TrainingRecord &mid = p->records()[10], &last = p->records()[19];
  EXPECT_EQ(mid.steps, 1);
  EXPECT_EQ(mid.reward, 0);
  EXPECT_EQ(mid.epsilon, 0.0050000000000000044);
  EXPECT_EQ(mid.extra[0], 0.077370457351207733);  // loss
  EXPECT_TRUE(std::isnan(mid.extra[1]));          // no greedy evaluation this episode
  EXPECT_EQ(last.extra[0], 0.036592048891591573);
  EXPECT_EQ(last.extra[1], 6.4340000000000002);  // the last greedy return, the flight act() keeps
}

TEST(Golden, A2c) {
  const auto p = trained("a2c", 200);
  expect_metrics(*p, {1, 1, 0.91420000000000012, 15, 10.433999999999999});
  ASSERT_EQ(p->records().size(), 200u);
  const TrainingRecord &mid = p->records()[100], &last = p->records()[199];
  EXPECT_EQ(mid.extra[0], 0.10139574855566025);   // actor loss
  EXPECT_EQ(mid.extra[1], 0.060161460191011429);  // critic loss
  EXPECT_EQ(mid.extra[2], 1.0944911241531372);    // entropy
  EXPECT_EQ(last.steps, 35);
  EXPECT_EQ(last.reward, 10.314000000000004);
  EXPECT_EQ(last.extra[1], 0.40856844186782837);
  EXPECT_EQ(last.extra[3], 10.433999999999999);
}

TEST(Golden, Ga) {
  const auto p = trained("ga", 25);
  expect_metrics(*p, {1, 1, 0.88120000000000032, 21, 10.398000000000001});
  ASSERT_EQ(p->records().size(), 25u);
  EXPECT_EQ(p->records()[0].steps, 29);
  EXPECT_EQ(p->records()[0].reward, 10.350000000000001);
  EXPECT_EQ(p->records()[0].extra[1], 3.9822800000000034);  // mean fitness
  EXPECT_EQ(p->records()[12].extra[1], 9.5095499999999902);
  EXPECT_EQ(p->records()[24].extra[0], 10.398000000000001);  // best fitness
  EXPECT_EQ(p->records()[24].extra[1], 9.5882599999999769);
}

}  // namespace
}  // namespace farlab
