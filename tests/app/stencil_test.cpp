#include "app/stencil.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../sim/ascii_field.h"
#include "sim/field.h"

namespace farlab::app {
namespace {

using farlab::testing::ascii_field;

// The shape drawn as rows of '#' (inside) and '.' (outside).
std::vector<std::string> drawn(Stencil stencil, int width, int height) {
  std::vector<std::string> rows;
  for (int y = 0; y < height; ++y) {
    std::string row;
    for (int x = 0; x < width; ++x) row += inside_stencil(stencil, width, height, {x, y}) ? '#' : '.';
    rows.push_back(row);
  }
  return rows;
}

TEST(Stencil, ShapesOnASixByFiveField) {
  // Circle: cell centres within the inscribed ellipse, semi-axes 3 and 2.5.
  EXPECT_EQ(drawn(Stencil::Circle, 6, 5), (std::vector<std::string>{
                                              ".####.",
                                              "######",
                                              "######",
                                              "######",
                                              ".####.",
                                          }));
  EXPECT_EQ(drawn(Stencil::L, 6, 5), (std::vector<std::string>{
                                         "###...",
                                         "###...",
                                         "######",
                                         "######",
                                         "######",
                                     }));
  EXPECT_EQ(drawn(Stencil::Corridor, 6, 5), (std::vector<std::string>{
                                                "......",
                                                "######",
                                                "######",
                                                "######",
                                                "......",
                                            }));
}

TEST(Stencil, CellsOutsideBecomeNoFlyAndLoseWhatStoodThere) {
  const Scenario s = ascii_field({
      "F.....",
      "......",
      "..P..B",
      "......",
      "O....P",
  });
  const std::optional<Scenario> shaped = apply_stencil(s, Stencil::Corridor);
  ASSERT_TRUE(shaped);
  EXPECT_EQ(shaped->no_fly.size(), 12u);
  EXPECT_TRUE(shaped->fires.empty());
  EXPECT_TRUE(shaped->obstacles.empty());
  EXPECT_EQ(shaped->pois, (std::vector<Cell>{{2, 2}}));
  EXPECT_EQ(shaped->base, (Cell{5, 2})) << "inside: it stays";
  EXPECT_FALSE(find_scenario_problem(*shaped));
  EXPECT_EQ(Field(*shaped).area(), 18);
}

TEST(Stencil, ABaseOutsideMovesToTheNearestFreeCellInside) {
  const Scenario s = ascii_field({
      "BP....",
      "PO....",
      "......",
      "......",
      "......",
  });
  // Circle on 6 x 5: (0, 0) is outside; (1, 0) and (0, 1) hold PoIs, (1, 1) an obstacle; the
  // free cells at distance^2 4 are (2, 0) and (0, 2): (2, 0) comes first in row-major order.
  const std::optional<Scenario> shaped = apply_stencil(s, Stencil::Circle);
  ASSERT_TRUE(shaped);
  EXPECT_EQ(shaped->base, (Cell{2, 0}));
  EXPECT_EQ(shaped->pois, (std::vector<Cell>{{1, 0}, {0, 1}}));
  EXPECT_FALSE(find_scenario_problem(*shaped));
}

TEST(Stencil, AStencilReplacesTheNoFlyCellsBefore) {
  const Scenario s = ascii_field({
      "XXXXXX",
      "XXXXXX",
      "..B...",
      "......",
      "......",
  });
  const std::optional<Scenario> shaped = apply_stencil(s, Stencil::L);
  ASSERT_TRUE(shaped);
  EXPECT_EQ(shaped->no_fly, (std::vector<Cell>{{3, 0}, {4, 0}, {5, 0}, {3, 1}, {4, 1}, {5, 1}}));
}

TEST(Stencil, NoFreeCellInsideLeavesTheFieldAsItWas) {
  const Scenario s = ascii_field({
      "BOOO",
      "OOOO",
      "OOOO",
  });
  EXPECT_FALSE(apply_stencil(s, Stencil::Corridor));
}

}  // namespace
}  // namespace farlab::app
