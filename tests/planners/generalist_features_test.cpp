#include <gtest/gtest.h>

#include "planners/generalist/candidate_features.h"
#include "sim/field_map.h"
#include "sim/map_text.h"

namespace farlab {
namespace {

// A 6x3 field worked by hand:
//   B.P..P    PoI 0 at (2,0): 2 from the fire, MR; PoI 1 at (5,0): 3.6, LR
//   ......
//   ..FP..    PoI 2 at (3,2): 1, HR
Field hand_field(double battery = 10) {
  Scenario s = map_scenario(parse_map_text("B.P..P\n......\n..FP..\n", "hand"), MapFormat::Text, "hand", "hand");
  s.params.CE = battery;
  return Field(std::move(s));
}

double feature(const Candidates& c, int row, std::string_view name) {
  for (int k = 0; k < kFeatureCount; ++k)
    if (feature_names()[k] == name) return c.features(row, k);
  ADD_FAILURE() << "no feature " << name;
  return 0;
}

TEST(GeneralistFeatures, HandWorkedField) {
  const Field f = hand_field();
  ASSERT_EQ(f.poi_count(), 3);
  ASSERT_EQ(f.pois()[0].cell, (Cell{2, 0}));
  ASSERT_EQ(f.pois()[1].cell, (Cell{5, 0}));
  ASSERT_EQ(f.pois()[2].cell, (Cell{3, 2}));
  const EpisodeState start = start_episode(f);
  const Present present(f, start);
  const PresentPaths paths(present);
  const Candidates c = candidates(paths, Decision::of(present));
  ASSERT_EQ(c.pois, (std::vector<int>{0, 1, 2, -1}));
  EXPECT_EQ(c.steps_there, (std::vector<int>{2, 5, 5, 0}));
  const double span = 9;  // width + height
  EXPECT_DOUBLE_EQ(feature(c, 0, "steps_there"), 2 / span);
  EXPECT_DOUBLE_EQ(feature(c, 1, "steps_home"), 5 / span);
  EXPECT_DOUBLE_EQ(feature(c, 2, "nearest_gap"), 3 / span);
  EXPECT_DOUBLE_EQ(feature(c, 3, "nearest_gap"), -2 / span);  // home: the UAV stands on it
  EXPECT_EQ(feature(c, 0, "moderate"), 1);
  EXPECT_EQ(feature(c, 1, "low"), 1);
  EXPECT_EQ(feature(c, 2, "high"), 1);
  EXPECT_EQ(feature(c, 3, "high") + feature(c, 3, "moderate") + feature(c, 3, "low"), 0);
  // Eq. 13 with one LR PoI out: HR 2, MR 1, LR 0.5.
  EXPECT_DOUBLE_EQ(feature(c, 0, "reward_share"), 0.5);
  EXPECT_DOUBLE_EQ(feature(c, 1, "reward_share"), 0.25);
  EXPECT_DOUBLE_EQ(feature(c, 2, "reward_share"), 1);
  // PoI 0 there and back: 4 steps and a visit.
  EXPECT_DOUBLE_EQ(feature(c, 0, "battery_after"), (10 - (4 * 0.055 + 0.011)) / 10);
  EXPECT_DOUBLE_EQ(feature(c, 1, "cost_share"), (10 * 0.055 + 0.011) / 10);
  // PoI 0 has both others within 3 steps, each of them only PoI 0.
  EXPECT_DOUBLE_EQ(feature(c, 0, "neighbours"), 2 / 8.0);
  EXPECT_DOUBLE_EQ(feature(c, 1, "neighbours"), 1 / 8.0);
  EXPECT_EQ(feature(c, 3, "is_home"), 1);
  EXPECT_EQ(feature(c, 0, "is_home"), 0);
  EXPECT_DOUBLE_EQ(feature(c, 2, "waiting_share"), 1);
  EXPECT_DOUBLE_EQ(feature(c, 2, "options_share"), 1);
}

TEST(GeneralistFeatures, AChoiceMovesTheDecision) {
  const Field f = hand_field();
  const EpisodeState start = start_episode(f);
  const Present present(f, start);
  const PresentPaths paths(present);
  const Decision first = Decision::of(present);
  const Candidates c = candidates(paths, first);
  const Decision there = after(paths, first, c, 2);  // to PoI 2 (HR)
  EXPECT_EQ(there.cell, f.index({3, 2}));
  EXPECT_EQ(there.steps, 5);
  EXPECT_DOUBLE_EQ(there.battery, 10 - 5 * 0.055 - 0.011);
  EXPECT_TRUE(there.taken.contains(2));
  const Candidates next = candidates(paths, there);
  EXPECT_EQ(next.pois, (std::vector<int>{0, 1, -1}));
  EXPECT_EQ(next.steps_there, (std::vector<int>{3, 4, 5}));
  EXPECT_DOUBLE_EQ(feature(next, 0, "waiting_share"), 2 / 3.0);
}

// A PoI the battery cannot visit and come home from is no candidate; home always is.
TEST(GeneralistFeatures, TheBatteryMasksCandidates) {
  const Field f = hand_field(0.5);  // PoI 0 costs 0.231, PoIs 1 and 2 0.561
  const EpisodeState start = start_episode(f);
  const Present present(f, start);
  const Candidates c = candidates(PresentPaths(present), Decision::of(present));
  EXPECT_EQ(c.pois, (std::vector<int>{0, -1}));
  EXPECT_DOUBLE_EQ(feature(c, 0, "options_share"), 1 / 3.0);
}

}  // namespace
}  // namespace farlab
