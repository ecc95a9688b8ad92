#include "planners/learning_speed.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "tests/planners/builtin_values.h"
#include "tests/planners/small_field.h"

namespace farlab {
namespace {

// Tuned Q-learning without polish and without its map-guided initial values: on the 5x5 field
// it needs some checkpoints before its greedy flight rescues all three PoIs and lands.
PlannerValues slow_qlearning() {
  PlannerValues values = testing::values_of("qlearning", "tuned-no-polish");
  values.set("guide", "0");
  values.set("optimism", "0");
  return values;
}

constexpr int kEvery = 5;

TEST(LearningSpeed, CountsTheFirstCheckpointWhoseGreedyFlightRescuesAllAndLands) {
  const auto field = testing::small_learning_field();
  // By hand: Q-learning trained in calls of kEvery episodes trains as one call does (its
  // epsilon, table and generator carry over), its greedy flight flown after each.
  const auto hand = testing::builtin_registry().make(field, slow_qlearning(), 7);
  int checkpoints = 0;
  bool all = false;
  while (!all && checkpoints < 400) {
    hand->train({kEvery, 0}, {}, {});
    ++checkpoints;
    all = rescues_all_and_lands(greedy_episode(*hand).metrics);
  }
  ASSERT_TRUE(all);
  ASSERT_GT(checkpoints, 1) << "the field is learnt at the first checkpoint: the test would not tell";
  // An exploring training episode rescued all before the greedy flight did: the count is not theirs.
  const auto& records = hand->records();
  const auto explored = std::find_if(records.begin(), records.end(), [&](const TrainingRecord& r) {
    return r.visited == field->poi_count() && r.reward > 0;
  });
  ASSERT_NE(explored, records.end());

  const auto measured = testing::builtin_registry().make(field, slow_qlearning(), 7);
  const LearningSpeed speed = train_until_all_rescued(*measured, {100000, 0}, kEvery, {}, {});
  EXPECT_TRUE(speed.reached);
  EXPECT_EQ(speed.episodes, checkpoints * kEvery);
  EXPECT_EQ(speed.checkpoints, checkpoints);
  EXPECT_EQ(measured->records().size(), static_cast<std::size_t>(checkpoints * kEvery));  // training stopped there
  EXPECT_GT(speed.seconds, 0);
  EXPECT_TRUE(rescues_all_and_lands(greedy_episode(*measured).metrics));
}

TEST(LearningSpeed, ABudgetSpentFirstIsNotReachedAndTheLastEpisodeIsACheckpoint) {
  const auto field = testing::small_learning_field();
  const auto planner = testing::builtin_registry().make(field, slow_qlearning(), 7);
  const LearningSpeed speed = train_until_all_rescued(*planner, {kEvery + 2, 0}, kEvery, {}, {});
  ASSERT_FALSE(speed.reached);
  EXPECT_EQ(speed.episodes, kEvery + 2);
  EXPECT_EQ(speed.checkpoints, 2);  // after episodes 5 and 7
}

TEST(LearningSpeed, AStopEndsTrainingAtOnce) {
  const auto planner = testing::builtin_registry().make(testing::small_learning_field(), slow_qlearning(), 7);
  std::stop_source stop;
  stop.request_stop();
  const LearningSpeed speed = train_until_all_rescued(*planner, {1000, 0}, kEvery, {}, stop.get_token());
  EXPECT_FALSE(speed.reached);
  EXPECT_EQ(speed.checkpoints, 0);
  EXPECT_TRUE(planner->records().empty());
}

TEST(LearningSpeed, CrOneMeansEveryPoiAndALanding) {
  Metrics m;
  m.coverage = 1;
  m.returned = true;
  EXPECT_TRUE(rescues_all_and_lands(m));
  m.returned = false;  // rescued all, out of battery on the way home
  EXPECT_FALSE(rescues_all_and_lands(m));
  m.returned = true;
  m.coverage = 0.9375;  // 15 of 16, landed
  EXPECT_FALSE(rescues_all_and_lands(m));
}

TEST(LearningSpeed, SummaryIsOverTheRunsThatReachedIt) {
  const std::array<LearningSpeed, 4> runs = {LearningSpeed{true, 30, 3.0, 3}, LearningSpeed{true, 10, 1.0, 1},
                                             LearningSpeed{false, 500, 50.0, 50}, LearningSpeed{true, 20, 4.0, 2}};
  const LearningSpeedSummary s = summarize(runs);
  EXPECT_EQ(s.runs, 4);
  EXPECT_EQ(s.reached, 3);
  EXPECT_EQ(s.episodes.median, 20);
  EXPECT_EQ(s.episodes.min, 10);
  EXPECT_EQ(s.episodes.max, 30);
  EXPECT_EQ(s.seconds.median, 3.0);
  EXPECT_EQ(s.seconds.max, 4.0);
  const LearningSpeedSummary two = summarize(std::span(runs).first(2));
  EXPECT_EQ(two.episodes.median, 20);  // the mean of the middle two
  EXPECT_EQ(summarize({}).reached, 0);
}

}  // namespace
}  // namespace farlab
