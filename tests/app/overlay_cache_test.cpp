#include "app/overlay_cache.h"

#include <gtest/gtest.h>

namespace farlab::app {
namespace {

using namespace std::chrono_literals;
using Clock = OverlayCache::Clock;

EpisodeState at_cell(int cell) {
  EpisodeState s;
  s.cell = cell;
  return s;
}

CellOverlay valued(double v) {
  CellOverlay i;
  i.value = {v};
  i.greedy = {Action::Land};
  return i;
}

TEST(OverlayCache, AsksForEachNewStateOnceWhenThePlannerIsNotLearning) {
  OverlayCache cache;
  const Clock::time_point t0{};
  EXPECT_EQ(cache.inspection(), nullptr);
  EXPECT_EQ(cache.request(at_cell(1), false, t0), at_cell(1));
  EXPECT_FALSE(cache.request(at_cell(1), false, t0 + 10s)) << "asked already; the answer is coming";
  cache.receive({at_cell(1), valued(1)});
  ASSERT_NE(cache.inspection(), nullptr);
  EXPECT_EQ(cache.inspection()->value[0], 1);
  EXPECT_FALSE(cache.request(at_cell(1), false, t0 + 20s));
  EXPECT_EQ(cache.request(at_cell(2), false, t0 + 20s), at_cell(2));
}

TEST(OverlayCache, AsksAgainWhileThePlannerLearnsButNoMoreOftenThanTheRefresh) {
  OverlayCache cache;
  const Clock::time_point t0{};
  EXPECT_TRUE(cache.request(at_cell(1), true, t0));
  EXPECT_FALSE(cache.request(at_cell(1), true, t0 + OverlayCache::kRefresh - 1ms));
  EXPECT_TRUE(cache.request(at_cell(1), true, t0 + OverlayCache::kRefresh));
  EXPECT_TRUE(cache.request(at_cell(3), true, t0 + OverlayCache::kRefresh + 1ms)) << "a new state at once";
}

TEST(OverlayCache, KeepsOnlyAnswersOfTheStateLastAskedAndShowsTheOldUntilThen) {
  OverlayCache cache;
  const Clock::time_point t0{};
  cache.request(at_cell(1), false, t0);
  cache.receive({at_cell(1), valued(1)});
  cache.request(at_cell(2), false, t0);
  cache.receive({at_cell(1), valued(5)});  // answered before the new request came
  ASSERT_NE(cache.inspection(), nullptr);
  EXPECT_EQ(cache.inspection()->value[0], 1) << "the stale answer is dropped, the last kept one shown";
  cache.receive({at_cell(2), valued(2)});
  EXPECT_EQ(cache.inspection()->value[0], 2);
}

TEST(OverlayCache, RefreshAsksAgainAndClearForgets) {
  OverlayCache cache;
  const Clock::time_point t0{};
  cache.request(at_cell(1), false, t0);
  cache.receive({at_cell(1), valued(1)});
  cache.refresh();
  EXPECT_NE(cache.inspection(), nullptr) << "shown until the new answer";
  EXPECT_EQ(cache.request(at_cell(1), false, t0), at_cell(1));
  cache.clear();
  EXPECT_EQ(cache.inspection(), nullptr);
  EXPECT_EQ(cache.request(at_cell(1), false, t0), at_cell(1));
}

}  // namespace
}  // namespace farlab::app
