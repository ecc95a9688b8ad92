#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/results_figure.h"
#include "tests/render/render_test_support.h"

namespace farlab {
namespace {

using namespace render;

// Two planners on two configurations of one preset.
std::vector<ResultRow> rows() {
  return {{"forest8", "8 PoIs", "qlearning", {}, {}, {}, 3},
          {"forest8", "8 PoIs", "oracle", {}, {}, {}, 3},
          {"forest8", "4 PoIs", "qlearning", {}, {}, {}, 3},
          {"forest8", "4 PoIs", "oracle", {}, {}, {}, 3}};
}

// Five charts of counts, three to a line: the last line holds two.
ResultsCharts five_counts() {
  ResultsCharts c;
  c.title = "Counts";
  for (int i = 0; i < 5; ++i)
    c.charts.push_back({"chart " + std::to_string(i),
                        {MeanStd{3, 0.5}, MeanStd{1, 0}, MeanStd{2, 0}, std::nullopt},
                        ChartScale::Count,
                        "PoIs"});
  c.charts[4].values[0] = MeanStd{-2, 0.5};  // a gap the oracle lost
  return c;
}

const BarPlacement* bar_of(const ResultsLayout& l, std::size_t row, std::size_t chart) {
  const auto b = std::find_if(l.bars.begin(), l.bars.end(),
                              [&](const BarPlacement& b) { return b.row == row && b.chart == chart; });
  return b == l.bars.end() ? nullptr : &*b;
}

TEST(ResultsCharts, PanelsAsGivenThreeToALine) {
  const auto r = rows();
  const ResultsCharts charts = five_counts();
  OffscreenRenderer renderer(1500, 1000);
  const ResultsLayout l = layout_results_figure(ImVec2(0, 0), ImVec2(1500, 1000), r, charts, renderer.fonts());
  EXPECT_EQ(l.title, "Counts");
  ASSERT_EQ(l.panels.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(l.panels[i].chart, i);
    EXPECT_EQ(l.panels[i].text.title, "chart " + std::to_string(i));
    EXPECT_EQ(l.panels[i].text.y_label, "PoIs");
  }
  // Columns share their x, lines their y; the second line lies below the first.
  EXPECT_EQ(l.panels[3].min.x, l.panels[0].min.x);
  EXPECT_EQ(l.panels[4].min.x, l.panels[1].min.x);
  EXPECT_EQ(l.panels[1].min.y, l.panels[0].min.y);
  EXPECT_GT(l.panels[3].min.y, l.panels[0].area.max.y);
  EXPECT_LT(l.panels[2].area.max.x, 1500);
  // A row without a value has no bar; the others one per chart.
  EXPECT_EQ(l.bars.size(), 5u * 3u);
  for (std::size_t c = 0; c < 5; ++c) EXPECT_EQ(bar_of(l, 3, c), nullptr);
}

TEST(ResultsCharts, ACountGoesBeyondOneAndBelowZeroWhereItsBarsDo) {
  const auto r = rows();
  const ResultsCharts charts = five_counts();
  OffscreenRenderer renderer(1500, 1000);
  const ResultsLayout l = layout_results_figure(ImVec2(0, 0), ImVec2(1500, 1000), r, charts, renderer.fonts());
  // Up to the highest error bar, 3.5; from 0, as no mean is below it (the std is no count of PoIs).
  EXPECT_GE(l.panels[0].area.y.hi, 3.5);
  EXPECT_LT(l.panels[0].area.y.hi, 3.5 + l.panels[0].area.y.step);
  EXPECT_DOUBLE_EQ(l.panels[0].area.y.lo, 0);
  // The bar of 3 is three times the bar of 1, from the zero line up.
  const BarPlacement* three = bar_of(l, 0, 0);
  const BarPlacement* one = bar_of(l, 1, 0);
  ASSERT_TRUE(three && one);
  const float zero = std::round(l.panels[0].area.y_pixel(0));
  EXPECT_EQ(three->max.y, zero);
  EXPECT_NEAR(zero - three->min.y, 3 * (zero - one->min.y), 1.5);
  // The chart with a -2 reaches below 0 and its bar hangs from the zero line.
  const PlotArea& gap = l.panels[4].area;
  EXPECT_LE(gap.y.lo, -2);
  const BarPlacement* negative = bar_of(l, 0, 4);
  ASSERT_NE(negative, nullptr);
  EXPECT_EQ(negative->min.y, std::round(gap.y_pixel(0)));
  EXPECT_NEAR(negative->max.y, gap.y_pixel(-2), 1);
}

TEST(ResultsCharts, ARatioStopsAtOneAndTheBarsAreDrawnWhereTheLayoutSays) {
  const auto r = rows();
  ResultsCharts charts;
  charts.charts.push_back(
      {"CR unseen", {MeanStd{0.9, 0.3}, MeanStd{0.45, 0}, std::nullopt, MeanStd{0.3, 0}}, ChartScale::Ratio, ""});
  OffscreenRenderer renderer(900, 600);
  const ResultsLayout l = layout_results_figure(ImVec2(0, 0), ImVec2(900, 600), r, charts, renderer.fonts());
  EXPECT_EQ(l.title, "Results of Forest8");
  ASSERT_EQ(l.panels.size(), 1u);
  EXPECT_DOUBLE_EQ(l.panels[0].area.y.hi, 1.0);
  const Image& image = renderer.render([&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
    draw_results_figure(dl, ImVec2(0, 0), size, r, charts, fonts);
  });
  const BarPlacement* half = bar_of(l, 1, 0);
  ASSERT_NE(half, nullptr);
  const int x = static_cast<int>(0.5f * (half->min.x + half->max.x));
  const int inside = static_cast<int>(std::round(l.panels[0].area.y_pixel(0.2)));
  const int above = static_cast<int>(std::round(l.panels[0].area.y_pixel(0.6)));
  EXPECT_TRUE(testing::near_color(image.rgb(x, inside), planner_color("oracle", 1)));
  EXPECT_FALSE(testing::near_color(image.rgb(x, above), planner_color("oracle", 1)));
}

}  // namespace
}  // namespace farlab
