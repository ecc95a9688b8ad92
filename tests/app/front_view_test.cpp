#include "app/front_view.h"

#include <gtest/gtest.h>

#include <memory>

#include "../sim/ascii_field.h"

namespace farlab::app {
namespace {

using farlab::testing::ascii_field;

std::shared_ptr<const Field> field_of(Scenario s) { return std::make_shared<const Field>(std::move(s)); }

// An HR PoI beside the fire and an LR one the other way: visiting both costs steps, so the
// front holds more than one point.
Scenario two_pois() { return ascii_field({"P.B.PF", "......"}); }

TEST(FrontView, ShowsTheExactFrontOfTheFieldAskedOnceItIsMade) {
  const std::shared_ptr<const Field> field = field_of(two_pois());
  FrontView view;
  EXPECT_EQ(view.shown(), nullptr);
  view.request(field);
  EXPECT_TRUE(view.pending());
  view.wait();
  ASSERT_TRUE(view.update());
  ASSERT_NE(view.shown(), nullptr);
  EXPECT_EQ(view.shown_field(), field);
  const FrontAnswer& shown = *view.shown();
  ASSERT_TRUE(shown.front.has_value());
  const ExactFront direct = exact_front(*field);
  ASSERT_EQ(shown.front->front.points.size(), direct.points.size());
  EXPECT_GT(direct.points.size(), 1u);
  for (std::size_t i = 0; i < direct.points.size(); ++i)
    EXPECT_EQ(shown.front->front.points[i].actions, direct.points[i].actions);
  EXPECT_GT(shown.front->volume, 0);
  // The same field again is no new work.
  view.request(field);
  EXPECT_FALSE(view.pending());
}

TEST(FrontView, SaysWhyASpreadingFireHasNoFront) {
  Scenario s = two_pois();
  s.dynamics = Dynamics{};
  FrontView view;
  view.request(field_of(s));
  view.wait();
  ASSERT_TRUE(view.update());
  ASSERT_NE(view.shown(), nullptr);
  EXPECT_FALSE(view.shown()->front.has_value());
  EXPECT_NE(view.shown()->refusal.find("static"), std::string::npos) << view.shown()->refusal;
}

TEST(FrontView, AnswersTheNewestFieldAsked) {
  const std::shared_ptr<const Field> first = field_of(two_pois());
  const std::shared_ptr<const Field> second = field_of(ascii_field({"B.P", "..F"}));
  FrontView view;
  view.request(first);
  view.request(second);
  view.wait();
  ASSERT_TRUE(view.update());
  EXPECT_EQ(view.shown_field(), second);
  EXPECT_FALSE(view.pending());
}

}  // namespace
}  // namespace farlab::app
