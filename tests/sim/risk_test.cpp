#include "sim/risk.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/field.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

TEST(Risk, ExactBoundariesOfEq3) {
  Params p;
  p.d_high = 1.0;
  p.d_mod = 2.0;
  EXPECT_EQ(classify_risk(1.0, p), Risk::High);  // d = d_high is HR
  EXPECT_EQ(classify_risk(std::nextafter(1.0, 2.0), p), Risk::Moderate);
  EXPECT_EQ(classify_risk(2.0, p), Risk::Moderate);  // d = d_mod is MR
  EXPECT_EQ(classify_risk(std::nextafter(2.0, 3.0), p), Risk::Low);
}

TEST(Risk, BoundariesOnTheGrid) {
  Params p;
  p.d_high = 1.0;
  p.d_mod = 2.0;
  // Fire at (0, 0); PoIs at distances 1, 1, sqrt 2, sqrt 5.
  const Field f(testing::ascii_field({"FP.", "PPP", "B.."}, p));
  ASSERT_EQ(f.poi_count(), 4);
  EXPECT_EQ(f.pois()[0].risk, Risk::High);      // (1, 0): d = 1
  EXPECT_EQ(f.pois()[1].risk, Risk::High);      // (0, 1): d = 1
  EXPECT_EQ(f.pois()[2].risk, Risk::Moderate);  // (1, 1): d = sqrt 2
  EXPECT_EQ(f.pois()[3].risk, Risk::Low);       // (2, 1): d = sqrt 5
}

TEST(Risk, DefaultThresholds) {
  const Params p;  // d_high 1.5 (the 8 neighbours), d_mod 3
  EXPECT_EQ(classify_risk(std::sqrt(2.0), p), Risk::High);
  EXPECT_EQ(classify_risk(2.0, p), Risk::Moderate);
  EXPECT_EQ(classify_risk(3.0, p), Risk::Moderate);
  EXPECT_EQ(classify_risk(std::sqrt(10.0), p), Risk::Low);
}

TEST(Risk, NoFiresMeansLowRisk) {
  const Field f(testing::ascii_field({"BP", "P."}));
  EXPECT_EQ(f.count(Risk::Low), 2);
  EXPECT_TRUE(std::isinf(f.pois()[0].fire_distance));
}

TEST(Risk, RecomputedWhenFiresChange) {
  Scenario s = testing::ascii_field({"B...", "....", "...P"});
  EXPECT_EQ(Field(s).pois()[0].risk, Risk::Low);
  s.fires.push_back({3, 1});
  EXPECT_EQ(Field(s).pois()[0].risk, Risk::High);
  s.fires = {{1, 2}};
  EXPECT_EQ(Field(s).pois()[0].risk, Risk::Moderate);
}

TEST(Risk, NearestFireDecides) {
  const std::vector<Cell> fires = {{10, 10}, {0, 3}, {4, 0}};
  EXPECT_DOUBLE_EQ(distance_to_nearest_fire({0, 0}, fires), 3.0);
}

}  // namespace
}  // namespace farlab
