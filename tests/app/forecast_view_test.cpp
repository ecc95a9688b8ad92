#include "app/forecast_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../sim/ascii_field.h"
#include "sim/present.h"

namespace farlab::app {
namespace {

using farlab::testing::ascii_field;

// A fire of p_burn 0.4 ticking every step: the members disagree on where it goes.
std::shared_ptr<const Field> spreading() {
  Scenario s = ascii_field({
      "F.....",
      "..P...",
      ".P...B",
  });
  Dynamics d;
  d.every = 1;
  d.p_burn = 0.4;
  s.dynamics = d;
  return std::make_shared<const Field>(s);
}

FireChances direct(const Field& field, const EpisodeState& state, const ForecastRequest& request) {
  return fire_chances(forecast_fire(Present(field, state), request));
}

void expect_same(const FireChances& a, const FireChances& b) {
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.members, b.members);
  EXPECT_EQ(a.burning, b.burning);
  ASSERT_EQ(a.lost.size(), b.lost.size());
  for (std::size_t p = 0; p < a.lost.size(); ++p)
    EXPECT_TRUE(a.lost[p] == b.lost[p] || (std::isnan(a.lost[p]) && std::isnan(b.lost[p]))) << "PoI " << p;
}

TEST(ForecastView, ShowsTheForecastOfTheStateAskedOnceItIsMade) {
  const std::shared_ptr<const Field> field = spreading();
  ForecastView view;
  EXPECT_EQ(view.shown(), nullptr);
  EXPECT_FALSE(view.pending());
  const EpisodeState start = start_episode(*field);
  const ForecastRequest request{300, 4, 2};
  view.request(field, start, request);
  EXPECT_TRUE(view.pending());
  view.wait();
  ASSERT_TRUE(view.update());
  EXPECT_FALSE(view.pending());
  ASSERT_NE(view.shown(), nullptr);
  expect_same(*view.shown(), direct(*field, start, request));
  EXPECT_GT(view.seconds(), 0);
  // The same ask again is no new work.
  view.request(field, start, request);
  EXPECT_FALSE(view.pending());
  EXPECT_FALSE(view.update());
}

TEST(ForecastView, KeepsTheLastAnswerShownUntilTheNewerOneComes) {
  const std::shared_ptr<const Field> field = spreading();
  ForecastView view;
  EpisodeState state = start_episode(*field);
  view.request(field, state, {200, 3, 0});
  view.wait();
  ASSERT_TRUE(view.update());
  const FireChances first = *view.shown();
  // Three ticks later, and a longer horizon: asked in a row, only the newest must be answered.
  for (int k = 0; k < 3; ++k) fire_tick(*field, state);
  view.request(field, state, {200, 3, 0});
  view.request(field, state, {200, 6, 0});
  expect_same(*view.shown(), first);
  view.wait();
  ASSERT_TRUE(view.update());
  EXPECT_FALSE(view.pending());
  expect_same(*view.shown(), direct(*field, state, {200, 6, 0}));
}

TEST(ForecastView, ClearForgetsTheAnswerAndOneOnTheWay) {
  const std::shared_ptr<const Field> field = spreading();
  ForecastView view;
  view.request(field, start_episode(*field), {2000, 30, 0});
  view.clear();
  EXPECT_FALSE(view.pending());
  view.wait();
  EXPECT_FALSE(view.update());
  EXPECT_EQ(view.shown(), nullptr);
  // Asked again after clear(), the same ask is made again.
  view.request(field, start_episode(*field), {2000, 30, 0});
  EXPECT_TRUE(view.pending());
  view.wait();
  EXPECT_TRUE(view.update());
  EXPECT_NE(view.shown(), nullptr);
}

TEST(ForecastView, AStaticFieldAnswersWithNothing) {
  const auto field = std::make_shared<const Field>(ascii_field({"B.", ".P"}));
  ForecastView view;
  view.request(field, start_episode(*field), {});
  view.wait();
  EXPECT_TRUE(view.update());
  EXPECT_FALSE(view.pending());
  EXPECT_EQ(view.shown(), nullptr);
}

}  // namespace
}  // namespace farlab::app
