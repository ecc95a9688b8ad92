#include <gtest/gtest.h>

#include "render/front_figure.h"
#include "render/offscreen_renderer.h"
#include "tests/render/render_test_support.h"

namespace farlab {
namespace {

using namespace render;

// A: all PoIs, the HR ones soonest; B: half, the HR ones late; C: none, no HR visit. A flight on A
// and a dominated one.
FrontPoints three_points(bool hr_objective) {
  FrontPoints p;
  p.title = "test";
  p.front = {{1.0, 0.70, 5.0}, {0.5, 0.85, 20.0}, {0.0, 0.99, std::nullopt}};
  p.flights = {{{1.0, 0.70, 5.0}, "on", true}, {{0.5, 0.60, 20.0}, "off", false}};
  p.hr_objective = hr_objective;
  if (!hr_objective)
    for (ObjectiveValues* v : {&p.front[0], &p.front[1], &p.flights[0].point, &p.flights[1].point}) v->hr_first.reset();
  return p;
}

std::uint32_t at(const Image& image, ImVec2 pixel) {
  return image.rgb(static_cast<int>(pixel.x), static_cast<int>(pixel.y));
}

TEST(FrontFigure, EachPanelColoursItsPointsByTheThirdObjective) {
  const FrontPoints p = three_points(true);
  OffscreenRenderer renderer(1600, 760);
  const FrontLayout l = layout_front_figure(ImVec2(0, 0), ImVec2(1600, 760), p, renderer.fonts());
  ASSERT_EQ(l.panels.size(), 2u);
  const FrontPanel &a = l.panels[0], &b = l.panels[1];
  EXPECT_EQ(a.projection, FrontProjection::CoverageEnergy);
  // (a): hr_first from 5 (best, violet) to 20 (amber); no HR visit is grey.
  EXPECT_EQ(front_colour(a, p.front[0]), kFrontScaleBest);
  EXPECT_EQ(front_colour(a, p.front[1]), kFrontScaleWorst);
  EXPECT_EQ(front_colour(a, p.front[2]), kFrontNoValue);
  // (b): CR from 0.5 to 1 among the points that have an hr_first; C has no place there.
  EXPECT_EQ(front_colour(b, p.front[0]), kFrontScaleBest);
  EXPECT_EQ(front_colour(b, p.front[1]), kFrontScaleWorst);
  EXPECT_FALSE(front_pixel(b, p.front[2]));
  // Higher CR is higher on (a), lower hr_first further left on (b).
  EXPECT_LT(front_pixel(a, p.front[0])->y, front_pixel(a, p.front[1])->y);
  EXPECT_LT(front_pixel(b, p.front[0])->x, front_pixel(b, p.front[1])->x);

  const Image image = renderer.render(
      [&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) { draw_front_figure(dl, ImVec2(0, 0), size, p, fonts); });
  EXPECT_TRUE(testing::near_color(at(image, *front_pixel(a, p.front[1])), kFrontScaleWorst, 3));
  EXPECT_TRUE(testing::near_color(at(image, *front_pixel(a, p.front[2])), kFrontNoValue, 3));
  EXPECT_TRUE(testing::near_color(at(image, *front_pixel(b, p.front[1])), kFrontScaleWorst, 3));
  // A click picks the nearest front point within reach, on either panel.
  EXPECT_EQ(front_point_at(l, p, *front_pixel(b, p.front[1]), 4), 1);
  EXPECT_EQ(front_point_at(l, p, *front_pixel(a, p.front[2]), 4), 2);
  EXPECT_EQ(front_point_at(l, p, ImVec2(1, 1), 4), -1);
}

TEST(FrontFigure, WithoutTheHrObjectiveOnePanelInOneColour) {
  const FrontPoints p = three_points(false);
  OffscreenRenderer renderer(1600, 760);
  const FrontLayout l = layout_front_figure(ImVec2(0, 0), ImVec2(1600, 760), p, renderer.fonts());
  ASSERT_EQ(l.panels.size(), 1u);
  EXPECT_FALSE(l.panels[0].coloured);
  const Image image = renderer.render(
      [&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) { draw_front_figure(dl, ImVec2(0, 0), size, p, fonts); });
  EXPECT_TRUE(testing::near_color(at(image, *front_pixel(l.panels[0], p.front[2])), kFrontScaleBest, 3));
  int amber = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) amber += testing::near_color(image.rgb(x, y), kFrontScaleWorst, 20);
  EXPECT_EQ(amber, 0);
}

}  // namespace
}  // namespace farlab
