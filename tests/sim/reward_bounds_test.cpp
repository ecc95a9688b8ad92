#include "sim/reward_bounds.h"

#include <gtest/gtest.h>

#include "sim/episode.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

using testing::ascii_field;

constexpr int kEnd = 0, kPoi = 1, kCol = 2, kPow = 3;

// 4x4: PoI 0 one cell from the fire (HR), PoIs 1 and 2 over 3 away (LR).
Scenario hr_and_two_lr() { return ascii_field({"BPF.", "....", "....", "P..P"}); }

TEST(RewardBounds, HandWorkedStaticField) {
  const Field f(hr_and_two_lr());
  ASSERT_EQ(f.count(Risk::High), 1);
  ASSERT_EQ(f.count(Risk::Low), 2);
  const RewardBounds b = reward_bounds(f);
  EXPECT_DOUBLE_EQ(b.high[kEnd], 6.0);  // Eq. 11: 2 x 3 PoIs
  EXPECT_DOUBLE_EQ(b.high[kPoi], 4.0);  // Eq. 13: the HR PoI while both LR wait, 2 x 2
  EXPECT_DOUBLE_EQ(b.low[kCol], -4.0 / 16);
  EXPECT_DOUBLE_EQ(b.low[kPow], -0.15 / 16);
  for (int part : {kEnd, kPoi}) EXPECT_EQ(b.low[part], 0.0);
  for (int part : {kCol, kPow}) EXPECT_EQ(b.high[part], 0.0);
}

TEST(RewardBounds, OnlyLowRiskPoisPayTheirConstant) {
  const Field f(ascii_field({"B..F", "....", "....", "P..."}));
  ASSERT_EQ(f.count(Risk::Low), 1);
  EXPECT_DOUBLE_EQ(reward_bounds(f).high[kPoi], 0.5);
}

TEST(RewardBounds, WhereTheFireSpreadsAnyPoiMayBeHighRiskWithTheOthersLow) {
  Scenario s = ascii_field({"B..F", "....", "....", "P..P"});
  s.dynamics = Dynamics{};
  const Field f(s);
  ASSERT_EQ(f.count(Risk::High), 0);
  EXPECT_DOUBLE_EQ(reward_bounds(f).high[kPoi], 2.0);  // one HR visit while the other PoI is LR
}

TEST(RewardBounds, EveryStepOfAFlightLiesWithin) {
  const Field f(hr_and_two_lr());
  const RewardBounds b = reward_bounds(f);
  EpisodeState s = start_episode(f);
  // Into the fire (a collision), to the HR PoI, round the field, home and land.
  const Action E = Action::East, S = Action::South, W = Action::West, N = Action::North;
  for (const Action a : {E, E, S, S, S, W, W, W, N, N, N, Action::Land}) {
    const StepResult r = step(f, s, a);
    const int part = static_cast<int>(r.part);
    EXPECT_GE(r.reward, b.low[part]);
    EXPECT_LE(r.reward, b.high[part]);
  }
  EXPECT_TRUE(s.done());
}

}  // namespace
}  // namespace farlab
