#include "app/record_curves.h"

#include <gtest/gtest.h>

#include <cmath>

namespace farlab::app {
namespace {

TrainingRecord record(int episode, int steps, double loss) {
  TrainingRecord r;
  r.episode = episode;
  r.steps = steps;
  r.reward = 2.5 * episode;
  r.reward_parts.poi = 1.5;
  r.visited = episode % 3;
  r.extra = {loss};
  return r;
}

TEST(RecordCurves, HoldsTheColumnsOfACurvesFile) {
  RecordCurves curves;
  const std::vector<std::string> extra = {"loss"};
  curves.reset(extra);
  curves.append(std::vector{record(1, 10, 0.5), record(2, 7, 0.25)});
  curves.append(std::vector{record(3, 4, 0.125)});
  const render::CurveTable& t = curves.table();
  ASSERT_EQ(t.rows(), 3u);
  for (std::string_view required : render::kRequiredCurveColumns) EXPECT_TRUE(t.find(required)) << required;
  EXPECT_EQ(*t.find("episode"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(*t.find("steps"), (std::vector<double>{10, 7, 4}));
  EXPECT_EQ(*t.find("reward"), (std::vector<double>{2.5, 5, 7.5}));
  EXPECT_EQ(*t.find("reward_poi"), (std::vector<double>{1.5, 1.5, 1.5}));
  EXPECT_EQ(*t.find("loss"), (std::vector<double>{0.5, 0.25, 0.125}));
  EXPECT_TRUE(std::isnan(t.find("epsilon")->front())) << "a planner without epsilon leaves it NaN";
}

TEST(RecordCurves, ResetStartsOver) {
  RecordCurves curves;
  curves.append(std::vector{record(1, 10, 0.5)});
  EXPECT_EQ(curves.rows(), 1u);
  EXPECT_FALSE(curves.table().find("loss")) << "no planner columns unless given";
  curves.reset({});
  EXPECT_EQ(curves.rows(), 0u);
}

TEST(RecordCurves, PreviewKeepsEvenlySpacedRowsAndTheLast) {
  RecordCurves curves;
  std::vector<TrainingRecord> records;
  for (int e = 1; e <= 1001; ++e) records.push_back(record(e, e, 0));
  curves.append(records);
  const render::CurveTable small = curves.preview(11);
  EXPECT_EQ(*small.find("episode"), (std::vector<double>{1, 101, 201, 301, 401, 501, 601, 701, 801, 901, 1001}));
  EXPECT_EQ(small.episodes_per_row, 100) << "the figure's moving mean spans that many more episodes";
  EXPECT_LE(curves.preview(10).rows(), 10u);
  EXPECT_EQ(curves.preview(10).find("episode")->back(), 1001) << "the newest episode is always shown";
  EXPECT_EQ(curves.preview(5000).rows(), 1001u) << "a small table is drawn whole";
}

}  // namespace
}  // namespace farlab::app
