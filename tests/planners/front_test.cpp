#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "planners/front/exact_front.h"
#include "planners/front/flight_placement.h"
#include "planners/front/front_hypervolume.h"
#include "planners/front/hypervolume.h"
#include "sim/generation.h"
#include "sim/random.h"
#include "tests/planners/front_brute_force.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

TEST(Hypervolume, TwoObjectivesIsTheStaircaseArea) {
  // Three steps of a staircase, 3 x 1 + 2 x 1 + 1 x 1; a dominated point and one level with the
  // reference on an objective add nothing.
  const std::vector<std::array<double, 2>> points = {{1, 3}, {2, 2}, {3, 1}, {1.5, 1.5}, {5, 0}};
  EXPECT_DOUBLE_EQ(hypervolume(points, {0, 0}), 6.0);
  // Against (1, 1) only (2, 2) and (1.5, 1.5) are beyond the reference, and the first holds the second.
  EXPECT_DOUBLE_EQ(hypervolume(points, {1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(hypervolume(std::vector<std::array<double, 2>>{}, {0, 0}), 0.0);
}

TEST(Hypervolume, ThreeObjectivesIsTheUnionOfBoxes) {
  EXPECT_DOUBLE_EQ(hypervolume(std::vector<std::array<double, 3>>{{2, 3, 4}}, {1, 1, 1}), 6.0);
  // 2 + 4 boxes overlapping in a unit cube.
  EXPECT_DOUBLE_EQ(hypervolume(std::vector<std::array<double, 3>>{{1, 1, 2}, {2, 2, 1}}, {0, 0, 0}), 5.0);
  // Three boxes of 2 whose pairs and triple overlap in the same unit cube: 6 - 3 + 1.
  EXPECT_DOUBLE_EQ(hypervolume(std::vector<std::array<double, 3>>{{2, 1, 1}, {1, 2, 1}, {1, 1, 2}}, {0, 0, 0}), 4.0);
  // A point inside another's box, and one not beyond the reference, add nothing.
  EXPECT_DOUBLE_EQ(hypervolume(std::vector<std::array<double, 3>>{{2, 3, 4}, {1.5, 2, 3}, {9, 9, 1}}, {1, 1, 1}), 6.0);
}

std::string point_text(const ObjectivePoint& p) {
  return std::to_string(p.visited) + " PoIs, " + std::to_string(p.steps) + " steps, HR " +
         std::to_string(p.hr_step_sum) + "/" + std::to_string(p.hr_visited);
}

TEST(ExactFront, ACorridorVisitsThePoiOnTheWay) {
  // B P0 P1 F over a row of obstacles: P1 (next to the fire) is HR, P0 MR; no flight reaches P1
  // without P0, so P1 alone is no point, though a route over free distances would make it one.
  const Field field(testing::ascii_field({"BPPF", "OOOO"}));
  ASSERT_EQ(field.pois()[1].risk, Risk::High);
  const ExactFront front = exact_front(field);
  ASSERT_EQ(front.points.size(), 3u);
  EXPECT_TRUE(front.hr_objective);
  const auto& all = front.points[0].point;
  EXPECT_EQ(all.visited, 2);
  EXPECT_EQ(all.steps, 5);
  EXPECT_EQ(all.hr_first(), 2.0);
  EXPECT_EQ(front.points[0].actions,
            (std::vector<Action>{Action::East, Action::East, Action::West, Action::West, Action::Land}));
  EXPECT_EQ(front.points[1].point.visited, 1);
  EXPECT_EQ(front.points[1].point.steps, 3);
  EXPECT_FALSE(front.points[1].point.hr_first());
  EXPECT_EQ(front.points[2].point.steps, 1);

  // CE 10 and E_base 0.055 leave 181 moves, then L: H = 182. Only the flight with an HR visit
  // spans volume: 1 x EC x (182 - 2).
  const FrontSpace space = front_space(field.params(), front.hr_objective);
  EXPECT_EQ(space.hr_reference, 182);
  std::vector<ObjectivePoint> points;
  for (const FrontPoint& f : front.points) points.push_back(f.point);
  const double volume = front_hypervolume(space, points);
  EXPECT_NEAR(volume, (10 - 5 * 0.055 - 2 * 0.011) / 10 * 180, 1e-9);

  const FlightPlacement on = place_flight(front, space, volume, all);
  EXPECT_EQ(on.standing, FrontStanding::OnFront);
  EXPECT_DOUBLE_EQ(*on.hypervolume_ratio, 1.0);
  // Hovering once before the landing: the same visits, one step more.
  const EpisodeRecord slow = replay(
      field, std::vector<Action>{Action::East, Action::East, Action::West, Action::Land, Action::West, Action::Land});
  const FlightPlacement off = place_flight(front, space, volume, objective_point(slow));
  EXPECT_EQ(off.standing, FrontStanding::Dominated);
  EXPECT_LT(*off.hypervolume_ratio, 1.0);
  EXPECT_GT(*off.hypervolume_ratio, 0.99);
  const FlightPlacement lost = place_flight(front, space, volume, objective_point(replay(field, {})));
  EXPECT_EQ(lost.standing, FrontStanding::NotLanded);
  EXPECT_EQ(*lost.hypervolume_ratio, 0.0);
}

TEST(ExactFront, EqualsEveryFlightExhaustedOnSmallRandomFields) {
  Rng rng(26);
  int tradeoffs = 0;  // fields whose front has two points of the same CR
  for (int trial = 0; trial < 300; ++trial) {
    GenerationRequest r;
    r.width = 3 + static_cast<int>(rng.below(4));
    r.height = 3 + static_cast<int>(rng.below(3));
    const int cells = r.width * r.height - 1;
    r.counts.fires = 1 + static_cast<int>(rng.below(3));
    r.counts.obstacles = static_cast<int>(rng.below(3));
    const int room = cells - r.counts.fires - r.counts.obstacles;
    r.counts.pois = 1 + static_cast<int>(rng.below(std::min(7, std::max(1, room / 2))));
    r.seed = trial;
    r.params.CE = 0.055 * (8 + static_cast<double>(rng.below(24)));
    // A step cap on some fields; on others visits cost nothing, so that flights of different
    // coverage tie on energy.
    if (trial % 3 == 1) r.params.max_steps = 6 + static_cast<int>(rng.below(20));
    if (trial % 3 == 2) r.params.alpha = 0;
    const Scenario s = generate_scenario(r);
    SCOPED_TRACE(s.name + " CE " + std::to_string(s.params.CE) + " trial " + std::to_string(trial));
    const Field field(s);
    const ExactFront front = exact_front(field);
    const std::vector<ObjectivePoint> expected = testing::brute_force_front(field);
    ASSERT_EQ(front.points.size(), expected.size());
    for (const ObjectivePoint& e : expected) {
      const bool found = std::any_of(front.points.begin(), front.points.end(),
                                     [&](const FrontPoint& f) { return same_objectives(f.point, e); });
      EXPECT_TRUE(found) << point_text(e);
    }
    for (std::size_t i = 1; i < front.points.size(); ++i)
      tradeoffs += front.points[i].point.visited == front.points[i - 1].point.visited;
  }
  EXPECT_GE(tradeoffs, 50);
}

TEST(ExactFront, RefusesASpreadingFireAndTooManyPois) {
  GenerationRequest r;
  r.width = r.height = 10;
  r.counts = {17, 2, 0};
  const Scenario many = generate_scenario(r);
  try {
    exact_front(Field(many));
    FAIL() << "17 PoIs taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 16"), std::string::npos) << e.what();
  }
  r.counts = {4, 2, 0};
  Scenario spreading = generate_scenario(r);
  spreading.dynamics = Dynamics{.every = 2, .p_burn = 0.3, .seed = 5};
  EXPECT_THROW(exact_front(Field(spreading)), std::invalid_argument);
}

}  // namespace
}  // namespace farlab
