#include "app/fire_preview.h"

#include <gtest/gtest.h>

#include <memory>

#include "../sim/ascii_field.h"

namespace farlab::app {
namespace {

using farlab::testing::ascii_field;

// p_burn 1 and no wind: each tick the fire takes every neighbour (8 of them) of a burning cell.
std::shared_ptr<const Field> spreading(bool flee) {
  Scenario s = ascii_field({
      "F.....",
      "......",
      ".P...B",
  });
  Dynamics d;
  d.every = 2;
  d.p_burn = 1;
  d.flee = flee;
  s.dynamics = d;
  return std::make_shared<const Field>(s);
}

TEST(FirePreview, AStaticFieldHasNothingToPreview) {
  FirePreview preview;
  preview.show(std::make_shared<const Field>(ascii_field({"B.", ".P"})));
  EXPECT_TRUE(preview.empty());
  preview.show(nullptr);
  EXPECT_TRUE(preview.empty());
}

TEST(FirePreview, ScrubsTheFireAndLosesThePoiItReaches) {
  const std::shared_ptr<const Field> field = spreading(false);
  FirePreview preview;
  preview.show(field);
  ASSERT_FALSE(preview.empty());
  EXPECT_EQ(preview.tick(), 0);
  // The fire reaches column 5 (Chebyshev distance 5) at tick 5, but the base never burns; row 2's
  // (4, 2) at tick 4, (5, 0) and (5, 1) at tick 5.
  EXPECT_EQ(preview.last_tick(), 5);
  preview.seek(1);
  EXPECT_TRUE(field->fire().burning(field->index({1, 1}), preview.tick()));
  EXPECT_EQ(preview.state().lost_count, 0);
  preview.seek(2);
  EXPECT_EQ(preview.step(), 4) << "tick 2 follows step 2 * every";
  EXPECT_EQ(preview.state().lost_count, 1) << "(1, 2) ignites at tick 2";
  EXPECT_TRUE(preview.state().lost.contains(0));
  preview.seek(99);
  EXPECT_EQ(preview.tick(), 5);
  preview.seek(1);
  EXPECT_EQ(preview.state().lost_count, 0) << "scrubbing back starts again";
  EXPECT_EQ(preview.state().tick, 1);
}

TEST(FirePreview, FleeingPoisMoveTickByTick) {
  const std::shared_ptr<const Field> field = spreading(true);
  FirePreview preview;
  preview.show(field);
  EXPECT_EQ(preview.last_tick(), 5 + 6 + 3) << "with flee, width + height ticks more for the PoIs";
  preview.seek(1);
  // Burning at tick 1: (1, 0), (0, 1), (1, 1). From (1, 2) the PoI's squared distance to the fire
  // is 1; east (2, 2) gives 2, west (0, 2) 1, north burns: it steps east.
  EXPECT_EQ(preview.state().poi_cells[0], field->index({2, 2}));
  EXPECT_EQ(preview.state().lost_count, 0);
  preview.seek(2);
  EXPECT_EQ(preview.state().lost_count, 1) << "(2, 2) ignites at tick 2";
}

TEST(FirePreview, AnotherFieldKeepsTheTickShown) {
  FirePreview preview;
  preview.show(spreading(false));
  preview.seek(3);
  preview.show(spreading(true));
  EXPECT_EQ(preview.tick(), 3);
  EXPECT_EQ(preview.state().lost_count, 1);
}

}  // namespace
}  // namespace farlab::app
