#include "planners/training_run.h"

#include <gtest/gtest.h>

namespace farlab {
namespace {

TEST(TrainingRun, PlansTheBudgetOrTheDefaultAfterTheEpisodesDone) {
  const TrainingRun by_default({0, 0}, 500, 20, {});
  EXPECT_EQ(by_default.planned(), 500);
  EXPECT_EQ(by_default.horizon(), 520);
  const TrainingRun budgeted({7, 0}, 500, 20, {});
  EXPECT_EQ(budgeted.planned(), 7);
  EXPECT_EQ(budgeted.horizon(), 27);
}

TEST(TrainingRun, MustStopWhenAskedByHand) {
  std::stop_source stop;
  const TrainingRun run({10, 0}, 500, 0, stop.get_token());
  EXPECT_FALSE(run.must_stop()) << "no time budget, no stop: only the episodes end it";
  EXPECT_FALSE(run.stop_requested());
  stop.request_stop();
  EXPECT_TRUE(run.must_stop());
  EXPECT_TRUE(run.stop_requested());
}

TEST(TrainingRun, ReportsAnEpisodeAgainstTheHorizon) {
  const TrainingRun run({5, 0}, 500, 3, {});
  TrainingRecord last;
  last.episode = 4;
  int calls = 0;
  run.report(
      [&](const TrainingProgress& p) {
        ++calls;
        EXPECT_EQ(p.episode, 4);
        EXPECT_EQ(p.total_episodes, 8);
        EXPECT_GE(p.seconds, 0);
        EXPECT_EQ(p.last, &last);
      },
      last);
  EXPECT_EQ(calls, 1);
  run.report({}, last);  // without a callback: nothing to report to
}

}  // namespace
}  // namespace farlab
