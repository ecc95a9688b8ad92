#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/figures.h"
#include "experiment/report.h"
#include "experiment/table4.h"
#include "tests/experiment/dynamic_records.h"

namespace farlab::experiment {
namespace {

namespace fs = std::filesystem;
using testing::dynamic_record;

class DynamicFigures : public ::testing::Test {
 protected:
  void SetUp() override { register_builtin_planners(registry_); }
  PlannerRegistry registry_;
};

const ResultFigure* find_figure(const std::vector<ResultFigure>& figures, const std::string& file) {
  const auto f = std::find_if(figures.begin(), figures.end(), [&](const ResultFigure& g) { return g.file == file; });
  return f == figures.end() ? nullptr : &*f;
}

const render::ResultsChart& chart_titled(const ResultFigure& f, const std::string& title) {
  const auto c = std::find_if(f.charts.charts.begin(), f.charts.charts.end(),
                              [&](const render::ResultsChart& c) { return c.title == title; });
  if (c == f.charts.charts.end()) throw std::runtime_error("no chart " + title);
  return *c;
}

TEST_F(DynamicFigures, RescuedAndLostByStartClassAndTheGapPerPlannerBesideTheResultsFigure) {
  const std::vector<ResultRecord> records = {dynamic_record(1, "qlearning", 2, 2), dynamic_record(2, "qlearning", 4, 0),
                                             dynamic_record(1, "oracle", 4, 0), dynamic_record(2, "oracle", 4, 0)};
  const std::vector<ResultFigure> figures = result_figures(make_table4(records, registry_));
  ASSERT_EQ(figures.size(), 2u);
  EXPECT_EQ(figures[0].file, "fig7.png");
  EXPECT_EQ(figures[0].charts.charts.size(), 3u) << "Figure 7 keeps CR, SR and EC";
  const ResultFigure* fire = find_figure(figures, "fire_forest8.png");
  ASSERT_NE(fire, nullptr);
  EXPECT_EQ(fire->height, kDynamicFigureHeight);
  ASSERT_EQ(fire->rows.size(), 2u);
  EXPECT_EQ(fire->rows[0].planner, "qlearning");
  EXPECT_EQ(fire->rows[1].planner, "oracle (clairvoyant ceiling)");
  // Three classes rescued, three lost, the gap; no robustness pair without unseen flights.
  ASSERT_EQ(fire->charts.charts.size(), 7u);
  EXPECT_EQ(fire->charts.columns, 3);
  for (const render::ResultsChart& c : fire->charts.charts) {
    EXPECT_EQ(c.scale, render::ChartScale::Count) << c.title;
    EXPECT_EQ(c.values.size(), 2u) << c.title;
  }
  // qlearning rescued 2 and 4 of the 3 LR PoIs less the HR one: 1 and 3; lost 2 and 0.
  const render::ResultsChart& lr = chart_titled(*fire, "LR PoIs rescued");
  ASSERT_TRUE(lr.values[0]);
  EXPECT_DOUBLE_EQ(lr.values[0]->mean, 2.0);
  EXPECT_DOUBLE_EQ(lr.values[0]->std, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(chart_titled(*fire, "LR PoIs lost").values[0]->mean, 1.0);
  EXPECT_DOUBLE_EQ(chart_titled(*fire, "HR PoIs rescued").values[1]->mean, 1.0);
  // The gap: the oracle's 4 minus 2 and 4; the oracle itself has none.
  const render::ResultsChart& gap = chart_titled(*fire, "Rescued: gap to the clairvoyant ceiling");
  ASSERT_TRUE(gap.values[0]);
  EXPECT_DOUBLE_EQ(gap.values[0]->mean, 1.0);
  EXPECT_FALSE(gap.values[1]);
}

TEST_F(DynamicFigures, UnseenFlightsAddCrOnItsOwnFireBesideCrOnUnseenFires) {
  std::vector<ResultRecord> records = {dynamic_record(1, "qlearning", 4, 0), dynamic_record(1, "ga", 2, 0)};
  records[0].unseen = testing::unseen_of(2, {0.5, 0.0}, {2, 0}, 1, {2, 2});
  const std::vector<ResultFigure> figures = result_figures(make_table4(records, registry_));
  const ResultFigure* fire = find_figure(figures, "fire_forest8.png");
  ASSERT_NE(fire, nullptr);
  ASSERT_EQ(fire->charts.charts.size(), 9u);
  const render::ResultsChart& own = chart_titled(*fire, "CR on its own fire");
  const render::ResultsChart& unseen = chart_titled(*fire, "CR on unseen fires");
  EXPECT_EQ(own.scale, render::ChartScale::Ratio);
  ASSERT_TRUE(own.values[0] && unseen.values[0]);
  EXPECT_DOUBLE_EQ(own.values[0]->mean, 1.0);
  EXPECT_DOUBLE_EQ(unseen.values[0]->mean, 0.5);
  EXPECT_FALSE(own.values[1]) << "ga flew no unseen fire: no bars";
  EXPECT_FALSE(unseen.values[1]);
}

class DynamicReport : public DynamicFigures {
 protected:
  void SetUp() override {
    DynamicFigures::SetUp();
    dir_ = fs::temp_directory_path() / ("farlab-dynamic-report-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The figures the report asks for, by file name.
  std::vector<std::string> painted(const std::vector<ResultRecord>& records) {
    std::ofstream out(dir_ / "results.jsonl");
    for (const ResultRecord& r : records) out << result_line(r);
    out.close();
    std::vector<std::string> files;
    write_report(dir_, registry_,
                 [&](const fs::path& png, const ResultFigure&) { files.push_back(png.filename().string()); });
    return files;
  }
  fs::path dir_;
};

TEST_F(DynamicReport, PaintsTheFireFigureOnlyForRowsOnSpreadingFire) {
  ResultRecord fixed = dynamic_record(1, "qlearning", 4, 0);
  fixed.dynamics.reset();
  fixed.start_risk = {};
  EXPECT_EQ(painted({fixed}), std::vector<std::string>{"fig7.png"});
  EXPECT_EQ(painted({dynamic_record(1, "qlearning", 4, 0)}),
            (std::vector<std::string>{"fig7.png", "fire_forest8.png"}));
}

}  // namespace
}  // namespace farlab::experiment
