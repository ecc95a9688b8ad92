#include <gtest/gtest.h>

#include <cmath>

#include "render/curves_figure.h"
#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/png_file.h"
#include "render/results_figure.h"
#include "sim/file_error.h"
#include "tests/render/render_test_support.h"

namespace farlab {
namespace {

using namespace render;

class Charts : public testing::TempFolderTest {};

std::vector<ResultRow> two_planners(double top) {
  // Two configurations, two planners; the highest CR is `top`, and a known bar is 0.2.
  return {{"forest8", "16 PoIs", "qlearning", {0.2, 0}, {1, 0}, {0.5, 0}, 3},
          {"forest8", "16 PoIs", "ga", {top, 0}, {1, 0}, {0.5, 0}, 3},
          {"forest8", "8 PoIs", "qlearning", {0.1, 0}, {1, 0}, {0.5, 0}, 3},
          {"forest8", "8 PoIs", "ga", {0.15, 0}, {1, 0}, {0.5, 0}, 3}};
}

// The pixel height of a bar read back from the PNG: from the axis up, while the column has
// the planner's colour.
int measured_height(const Image& image, const BarPlacement& bar, std::uint32_t color) {
  const int x = static_cast<int>(0.5f * (bar.min.x + bar.max.x));
  int y = static_cast<int>(bar.max.y) - 1;
  int n = 0;
  while (y >= 0 && testing::near_color(image.rgb(x, y), color)) --y, ++n;
  return n;
}

TEST_F(Charts, BarHeightsFollowTheDataRange) {
  int height_low = 0, height_high = 0;
  for (double top : {0.4, 0.8}) {
    const auto rows = two_planners(top);
    OffscreenRenderer renderer(1200, 600);
    const ResultsLayout l =
        layout_results_figure(ImVec2(0, 0), ImVec2(1200, 600), rows, paper_charts(rows), renderer.fonts());
    write_png_file(path("bars.png"), renderer.render([&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
      draw_results_figure(dl, ImVec2(0, 0), size, rows, paper_charts(rows), fonts);
    }));
    const Image image = testing::load_png(path("bars.png"));
    ASSERT_EQ(image.width, 1200);
    // The CR axis ends at the highest bar, a round number here.
    const PlotArea& cr = l.panels[0].area;
    EXPECT_DOUBLE_EQ(cr.y.lo, 0);
    EXPECT_NEAR(cr.y.hi, top, 1e-12);
    // The qlearning bar on 16 PoIs (row 0) is 0.2: its share of the plot's height.
    const auto bar =
        std::find_if(l.bars.begin(), l.bars.end(), [](const BarPlacement& b) { return b.row == 0 && b.chart == 0; });
    ASSERT_NE(bar, l.bars.end());
    const double expected = 0.2 / top * (cr.max.y - cr.min.y);
    const int measured = measured_height(image, *bar, planner_color("qlearning", 0));
    EXPECT_NEAR(measured, expected, 1.5) << "top " << top;
    (top == 0.4 ? height_low : height_high) = measured;
  }
  EXPECT_NEAR(height_low, 2.0 * height_high, 3);
}

TEST_F(Charts, ErrorBarsAreDrawnAboveTheBars) {
  std::vector<ResultRow> rows = two_planners(0.6);
  rows[0].coverage.std = 0.1;
  OffscreenRenderer renderer(1200, 600);
  const ResultsLayout l =
      layout_results_figure(ImVec2(0, 0), ImVec2(1200, 600), rows, paper_charts(rows), renderer.fonts());
  const Image& image = renderer.render([&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
    draw_results_figure(dl, ImVec2(0, 0), size, rows, paper_charts(rows), fonts);
  });
  const BarPlacement& bar = l.bars[0];
  ASSERT_EQ(bar.row, 0u);
  const PlotArea& cr = l.panels[0].area;
  const int x = static_cast<int>(std::round(0.5f * (bar.min.x + bar.max.x)));
  const int above = static_cast<int>(std::round(cr.y_pixel(0.25)));  // between mean 0.2 and mean + std 0.3
  EXPECT_TRUE(testing::near_color(image.rgb(x, above), palette::kInk, 40));
  EXPECT_TRUE(testing::near_color(image.rgb(x + 4, above), planner_color("ga", 1)) ||
              testing::near_color(image.rgb(x + 4, above), palette::kPaper));
}

TEST_F(Charts, CurveAxesFollowTheData) {
  CurveTable t;
  t.names = {"episode", "steps", "collisions", "reward", "visited", "epsilon"};
  t.columns.resize(6);
  for (int e = 1; e <= 400; ++e) {
    t.columns[0].push_back(e);
    t.columns[1].push_back(130 - 0.25 * e);  // 129.75 down to 30
    t.columns[2].push_back(e < 100 ? 3 : 0);
    t.columns[3].push_back(-2 + 0.01 * e);
    t.columns[4].push_back(std::min(8, e / 20));
    t.columns[5].push_back(std::pow(0.99, e));
  }
  OffscreenRenderer renderer(1200, 900);
  const CurvesLayout l = layout_curves_figure(ImVec2(0, 0), ImVec2(1200, 900), t, "synthetic", renderer.fonts());
  const AxisRange& steps = l.panels[0].area.y;
  EXPECT_LE(steps.lo, 30);
  EXPECT_GT(steps.lo, 30 - steps.step);
  EXPECT_GE(steps.hi, 129.75);
  EXPECT_LT(steps.hi, 129.75 + steps.step);
  EXPECT_DOUBLE_EQ(l.panels[0].area.x.lo, 1);
  EXPECT_DOUBLE_EQ(l.panels[0].area.x.hi, 400);
  const AxisRange& reward = l.panels[2].area.y;  // no reward_poi column: the reward column
  EXPECT_EQ(l.panels[2].column, "reward");
  EXPECT_LE(reward.lo, -1.99);
  EXPECT_GE(reward.hi, 2.0);
  // The smoothed steps line goes through the middle of the plot where the data does.
  write_png_file(path("curves.png"), renderer.render([&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
    draw_curves_figure(dl, ImVec2(0, 0), size, t, "synthetic", fonts);
  }));
  const Image image = testing::load_png(path("curves.png"));
  const PlotArea& a = l.panels[0].area;
  const ImVec2 p = a.map(200, 130 - 0.25 * 200);
  bool dark_blue = false;
  for (int dy = -2; dy <= 2; ++dy)
    dark_blue |= testing::near_color(image.rgb(static_cast<int>(p.x), static_cast<int>(p.y) + dy), 0x2166AC, 20);
  EXPECT_TRUE(dark_blue);
}

TEST(CurvesFile, ReadsColumnsByName) {
  const CurveTable t = parse_curves(
      "episode,steps,collisions,reward,visited,epsilon,loss\n1,10,2,-0.5,0,1,\n2,8,0,1.5,1,0.9,0.25\n", "c.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ((*t.find("steps"))[1], 8);
  EXPECT_TRUE(std::isnan((*t.find("loss"))[0]));
  EXPECT_EQ((*t.find("loss"))[1], 0.25);
  EXPECT_EQ(t.find("reward_poi"), nullptr);
}

TEST(CurvesFile, RejectsWithTheLineAndColumn) {
  const auto message = [](const char* text) {
    try {
      parse_curves(text, "c.csv");
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("episode,steps,collisions,reward\n1,2,3,4\n"), "c.csv: line 1: no column visited in the header");
  EXPECT_EQ(message("episode,steps,collisions,reward,visited\n1,2,3,x,5\n"), "c.csv: line 2: reward: not a number: x");
  EXPECT_EQ(message("episode,steps,collisions,reward,visited\n1,2,3\n"), "c.csv: line 2: 3 values for 5 columns");
  EXPECT_EQ(message("episode,steps,collisions,reward,visited\n"), "c.csv: no episodes after the header");
  EXPECT_EQ(message(""), "c.csv: no header line");
}

TEST(ResultsFile, GroupsByConfigurationAndPlannerWithMeanAndStd) {
  const ResultsSummary s = summarise_results(
      R"({"preset":"forest8","pois":8,"fires":4,"obstacles":2,"seed":0,"planner":"ga","coverage":0.5,"safety":1,"energy":0.5}
{"preset":"forest8","pois":8,"fires":4,"obstacles":2,"seed":1,"planner":"ga","coverage":0.7,"safety":1,"energy":0.7}
{"preset":"forest8","pois":16,"fires":8,"obstacles":4,"seed":0,"planner":"qlearning","coverage":0.9,"safety":1,"energy":0.6}
{"preset":"forest8","pois":8,"fires":4,"obstacles":2,"seed":0,"planner":"qlearning","coverage":1,"safety":1,"energy":0.8}
{"planner":"qlea)",
      "r.jsonl");
  ASSERT_EQ(s.rows.size(), 3u);
  EXPECT_EQ(s.warnings.size(), 1u);
  // Most PoIs first; the paper's planner order within a configuration.
  EXPECT_EQ(s.rows[0].configuration, "16 PoIs\n8 fires, 4 obst.");
  EXPECT_EQ(s.rows[1].planner, "qlearning");
  EXPECT_EQ(s.rows[2].planner, "ga");
  EXPECT_EQ(s.rows[2].group, "forest8");
  EXPECT_EQ(s.rows[2].runs, 2);
  EXPECT_NEAR(s.rows[2].coverage.mean, 0.6, 1e-12);
  EXPECT_NEAR(s.rows[2].coverage.std, std::sqrt(0.02), 1e-12);
}

TEST(ResultsFile, ShowsPlannerPresetsWhenAPlannerHasSeveral) {
  const ResultsSummary s = summarise_results(
      R"({"configuration":{"preset":"forest10","pois":8},"planner":"qlearning","preset":"paper","coverage":0.5,"safety":1,"energy":0.5}
{"configuration":{"preset":"forest10","pois":8},"planner":"qlearning","preset":"tuned","coverage":0.9,"safety":1,"energy":0.5}
)",
      "r.jsonl");
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_EQ(s.rows[0].group, "forest10");
  EXPECT_EQ(s.rows[0].planner, "qlearning (paper)");
  EXPECT_EQ(s.rows[1].planner, "qlearning (tuned)");
}

TEST(ResultsFile, ReadsTheExperimentRunnersLines) {
  // As experiment writes them: the preset at the top, counts in `configuration`, the planner's
  // preset in `planner_preset`; runs on the user's own files name the file instead.
  const ResultsSummary s = summarise_results(
      R"({"format":"farlab-result/1","preset":"forest12","configuration":{"pois":16,"fires":8,"obstacles":0},"scenario":"forest12-16-8-0-s1","seed":1,"planner":"oracle","planner_preset":"best","coverage":1,"safety":1,"energy":0.6,"steps":60}
{"format":"farlab-result/1","scenario_file":"mine/a.json","scenario":"a","seed":1,"planner":"oracle","planner_preset":"best","coverage":0.5,"safety":1,"energy":0.7}
)",
      "results.jsonl");
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_EQ(s.rows[0].group, "scenarios");
  EXPECT_EQ(s.rows[0].configuration, "mine/a.json");
  EXPECT_EQ(s.rows[1].group, "forest12");
  EXPECT_EQ(s.rows[1].configuration, "16 PoIs\n8 fires, 0 obst.");
  EXPECT_EQ(s.rows[1].planner, "oracle");
}

TEST(ResultsFile, RejectsBadLinesByNumberAndField) {
  const auto message = [](const char* text) {
    try {
      summarise_results(text, "r.jsonl");
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("{\"planner\":\"ga\",\"safety\":1,\"energy\":1}\n"), "r.jsonl: line 1: coverage: is missing");
  EXPECT_EQ(message("not json\n{\"planner\":\"ga\",\"coverage\":1,\"safety\":1,\"energy\":1}\n"),
            "r.jsonl: line 1: not a JSON object");
  EXPECT_EQ(message("{\"coverage\":1,\"safety\":1,\"energy\":1}\n"), "r.jsonl: line 1: planner: is missing");
  EXPECT_EQ(message("{\"planner\":\"ga\",\"coverage\":\"1\",\"safety\":1,\"energy\":1}\n"),
            "r.jsonl: line 1: coverage: must be a number, got string");
  EXPECT_EQ(message("\n\n"), "r.jsonl: no results");
}

TEST(ChartAxes, RoundTicksCoverTheData) {
  const AxisRange r = data_range(0.03, 0.87, 5, true);
  EXPECT_DOUBLE_EQ(r.lo, 0);
  EXPECT_NEAR(r.hi, 1.0, 1e-12);
  EXPECT_NEAR(r.step, 0.2, 1e-12);
  EXPECT_EQ(r.ticks.size(), 6u);
  EXPECT_EQ(tick_label(0.4, 0.2), "0.4");
  EXPECT_EQ(tick_label(250000, 50000), "250k");
  EXPECT_EQ(tick_label(-2, 1), "\u22122");
  EXPECT_EQ(tick_label(0.25, 0.05), "0.25");
  EXPECT_EQ(tick_label(0.3, 0.1), "0.3");
  EXPECT_EQ(tick_label(0.002, 0.001), "0.002");
  EXPECT_EQ(tick_label(1500000, 500000), "1.5M");
  EXPECT_EQ(tick_label(3, 1e-9), "3.000000");  // at most 6 decimals
  const AxisRange one = data_range(5, 5, 5);
  EXPECT_LT(one.lo, 5);
  EXPECT_GT(one.hi, 5);
}

TEST(ChartAxes, DecadeIsThePowerOfTenAtOrBelow) {
  for (int k = -20; k <= 20; ++k) {
    const double p = std::pow(10.0, k);  // a power of ten is where pow agrees on every processor
    EXPECT_EQ(decade(p), p) << k;
    EXPECT_EQ(decade(2.5 * p), p) << k;
    EXPECT_EQ(decade(std::nextafter(p, 0.0)), std::pow(10.0, k - 1)) << k;
  }
  EXPECT_EQ(decade(0.2), 0.1);
  EXPECT_EQ(decade(999), 100);
  EXPECT_EQ(decade(0.0), 1);
  EXPECT_EQ(decade(INFINITY), 1);
}

TEST(ChartCurves, SmoothingWindowIsOnePercentRoundedDown) {
  EXPECT_EQ(smoothing_window(10), 1);
  EXPECT_EQ(smoothing_window(50), 5);
  EXPECT_EQ(smoothing_window(999), 5);
  EXPECT_EQ(smoothing_window(1000), 10);
  EXPECT_EQ(smoothing_window(3000), 20);
  EXPECT_EQ(smoothing_window(100000), 1000);
  EXPECT_EQ(smoothing_window(700000), 5000);
}

}  // namespace
}  // namespace farlab
