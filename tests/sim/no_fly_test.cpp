#include <gtest/gtest.h>

#include <set>

#include "sim/episode.h"
#include "sim/field_check.h"
#include "sim/generation.h"
#include "sim/grid_distances.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

using testing::ascii_field;
constexpr Action E = Action::East, S = Action::South;

// 4x4 with 6 no-fly cells: M*M = 10, so r_pow = -0.015 and r_col = -0.4.
Field shaped_field() { return Field(ascii_field({"B.XX", ".F.X", "P..X", "..XX"})); }

TEST(NoFly, MovingIntoOneIsLikeLeavingTheField) {
  const Field f = shaped_field();
  EXPECT_EQ(f.area(), 10);
  EpisodeState s = start_episode(f);
  ASSERT_EQ(step(f, s, E).event, StepEvent::Blind);
  const StepResult r = step(f, s, E);  // (2, 0) is no-fly
  EXPECT_EQ(r.event, StepEvent::OutOfField);
  EXPECT_EQ(r.part, RewardPart::Pow);
  EXPECT_DOUBLE_EQ(r.reward, -0.015);
  EXPECT_DOUBLE_EQ(r.energy, 0.055);
  EXPECT_EQ(f.cell(s.cell), (Cell{1, 0}));
  EXPECT_EQ(s.collisions, 0);
  EXPECT_EQ(f.target(f.index({1, 0}), E), -1);
  EXPECT_EQ(f.kind(f.index({2, 0})), CellKind::NoFly);
}

TEST(NoFly, RewardsCountOnlyTheCellsOfTheArea) {
  const Field f = shaped_field();
  EXPECT_DOUBLE_EQ(f.blind_reward(), -0.15 / 10);     // Eq. 14
  EXPECT_DOUBLE_EQ(f.collision_reward(), -4.0 / 10);  // Eq. 12
  EpisodeState s = start_episode(f);
  step(f, s, S);
  const StepResult r = step(f, s, E);  // (1, 1) is fire
  EXPECT_EQ(r.event, StepEvent::Collision);
  EXPECT_DOUBLE_EQ(r.reward, -0.4);
}

TEST(NoFly, ClosedCellsKeepFlightDistancesInsideTheShape) {
  const Field f(ascii_field({"B...", "XXX.", "P..."}));
  std::vector<int> d;
  grid_distances(f.width(), f.height(), f.closed(), f.base_index(), d);
  EXPECT_EQ(d[f.index({0, 2})], 8);  // around the no-fly wall, not 2 straight down
  EXPECT_EQ(d[f.index({0, 1})], -1);
}

TEST(NoFly, NothingStandsOnANoFlyCell) {
  Scenario s = ascii_field({"B.X", "..P", "..."});
  s.pois.push_back({2, 0});
  const auto problem = find_scenario_problem(s);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->field, "no_fly[0]");
  EXPECT_EQ(problem->message, "cell (2, 0) is already used by pois[1]");
  s = ascii_field({"B.X", "..P", "..."});
  s.no_fly.push_back({0, 0});
  EXPECT_EQ(find_scenario_problem(s)->message, "cell (0, 0) is already used by base");
}

TEST(NoFly, FieldCheckNamesAPoiWalledInByNoFlyCells) {
  const auto issues = check_field(ascii_field({"B..X.", "...XP", "...XX", "P...."}));
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].kind, FieldIssueKind::UnreachablePoi);
  EXPECT_EQ(issues[0].cells, (std::vector<Cell>{{4, 1}}));
  EXPECT_EQ(issues[0].message, "PoI has no fire-, obstacle- and no-fly-free path from the base: (4, 1)");

  const auto walled = check_field(ascii_field({"BX.", "XP.", "..."}));
  ASSERT_EQ(walled.size(), 2u);
  EXPECT_EQ(walled[0].kind, FieldIssueKind::BaseWalledIn);
  EXPECT_EQ(walled[0].cells, (std::vector<Cell>{{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_EQ(walled[0].message, "the base at (0, 0) is walled in by fire, obstacles or no-fly cells on every side");
}

// An L-shaped 10x10 field: the top-right 6x6 square is outside the area.
GenerationRequest l_shape(std::uint64_t seed) {
  GenerationRequest r;
  r.width = r.height = 10;
  r.counts = {12, 6, 4};
  r.seed = seed;
  for (int y = 0; y < 6; ++y)
    for (int x = 4; x < 10; ++x) r.no_fly.push_back({x, y});
  return r;
}

TEST(NoFly, GenerationDrawsInsideTheShapeOnly) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const Scenario s = generate_scenario(l_shape(seed));
    EXPECT_EQ(s.no_fly, l_shape(seed).no_fly);
    EXPECT_TRUE(check_field(s).empty()) << seed;
    for (const auto* list : {&s.fires, &s.obstacles, &s.pois})
      for (Cell c : *list) EXPECT_FALSE(c.x >= 4 && c.y < 6) << to_string(c) << " seed " << seed;
  }
}

TEST(NoFly, GenerationInAShapeIsAPureFunctionOfTheRequest) {
  const Scenario s = generate_scenario(l_shape(5));
  EXPECT_EQ(s, generate_scenario(l_shape(5)));
  EXPECT_NE(s.pois, generate_scenario(l_shape(6)).pois);
  // Pinned once: the draw over the shape's cells in row-major order.
  EXPECT_EQ(s.fires, (std::vector<Cell>{{7, 7}, {1, 0}, {9, 8}, {5, 9}, {3, 3}, {2, 5}}));
}

TEST(NoFly, GenerationRefusesCountsThatDoNotFitTheShape) {
  GenerationRequest r = l_shape(1);
  r.counts = {40, 20, 4};  // 64 cells besides the base and the 36 no-fly ones: one too many
  EXPECT_THROW(generate_scenario(r), std::invalid_argument);
  r.no_fly.push_back({0, 0});
  EXPECT_THROW(generate_scenario(r), std::invalid_argument);
}

}  // namespace
}  // namespace farlab
