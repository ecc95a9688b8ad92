#include "planners/ddqn/n_step_buffer.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/planners/small_field.h"

namespace farlab {
namespace {

EpisodeState at_step(int steps) {
  EpisodeState s;
  s.steps = steps;
  return s;
}

TEST(NStepBuffer, FoldsDiscountedRewardsAndFlushesAtTheEnd) {
  const auto field = testing::small_learning_field();
  NStepBuffer buffer(3, 0.5);
  std::vector<Transition> out;
  const auto emit = [&](const Transition& t) { out.push_back(t); };
  const double rewards[] = {1, 2, 4, 8};
  for (int t = 0; t < 4; ++t) buffer.push(field, at_step(t), Action::East, rewards[t], at_step(t + 1), t == 3, emit);
  ASSERT_EQ(out.size(), 4u);
  // From s0 after three steps: 1 + 0.5 * 2 + 0.25 * 4, then Q(s3) at 0.5^3.
  EXPECT_EQ(out[0].state.steps, 0);
  EXPECT_EQ(out[0].next.steps, 3);
  EXPECT_EQ(out[0].reward, 3.0f);
  EXPECT_EQ(out[0].discount, 0.125f);
  EXPECT_FALSE(out[0].terminal);
  // The end flushes s1, s2, s3, each to the terminal s4.
  const float sums[] = {2 + 0.5 * 4 + 0.25 * 8, 4 + 0.5 * 8, 8};
  for (int k = 1; k < 4; ++k) {
    EXPECT_EQ(out[k].state.steps, k);
    EXPECT_EQ(out[k].next.steps, 4);
    EXPECT_EQ(out[k].reward, sums[k - 1]);
    EXPECT_TRUE(out[k].terminal);
    EXPECT_EQ(out[k].world, field);
  }
  // A cleared buffer starts afresh: one step of n = 3 emits nothing.
  buffer.clear();
  out.clear();
  buffer.push(field, at_step(0), Action::East, 1, at_step(1), false, emit);
  EXPECT_TRUE(out.empty());
}

TEST(NStepBuffer, OneStepIsAlgorithm2sTransition) {
  const auto field = testing::small_learning_field();
  NStepBuffer buffer(1, 0.99);
  std::vector<Transition> out;
  buffer.push(field, at_step(0), Action::South, -0.25, at_step(1), false,
              [&](const Transition& t) { out.push_back(t); });
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].reward, -0.25f);
  EXPECT_EQ(out[0].discount, static_cast<float>(0.99));
  EXPECT_EQ(out[0].action, Action::South);
}

}  // namespace
}  // namespace farlab
