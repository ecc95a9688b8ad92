// Spreading fire (SPEC section 7) on hand-worked fields.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/episode_record.h"
#include "sim/fire_random.h"
#include "sim/world.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

using testing::ascii_field;
constexpr Action N = Action::North, E = Action::East, S = Action::South, W = Action::West, L = Action::Land;

Scenario dynamic(Scenario s, double p_burn, int every = 1, bool flee = false) {
  Dynamics d;
  d.every = every;
  d.p_burn = p_burn;
  d.seed = 7;
  d.flee = flee;
  s.dynamics = d;
  return s;
}

// The arrival-time map as rows: the tick each cell ignites (0-9, then a-z), '-' never, B base.
std::vector<std::string> arrival_rows(const Field& f) {
  std::vector<std::string> rows(f.height(), std::string(f.width(), '-'));
  for (int i = 0; i < f.cell_count(); ++i) {
    const Cell c = f.cell(i);
    const int t = f.fire().ignition_tick(i);
    if (f.kind(i) == CellKind::Base)
      rows[c.y][c.x] = 'B';
    else if (f.kind(i) == CellKind::Obstacle)
      rows[c.y][c.x] = '#';
    else if (t != kNeverBurns)
      rows[c.y][c.x] = static_cast<char>(t < 10 ? '0' + t : 'a' + t - 10);
  }
  return rows;
}

TEST(FireSpread, PBurnOneBurnsOneRingPerTickAndSparesObstaclesAndBase) {
  const Field f(
      dynamic(ascii_field({"B......", ".......", ".......", "...F...", ".......", "....O..", "......."}), 1.0));
  // Chebyshev distance from (3, 3); the obstacle never burns, but the fire goes round it.
  EXPECT_EQ(arrival_rows(f),
            (std::vector<std::string>{"B333333", "3222223", "3211123", "3210123", "3211123", "3222#23", "3333333"}));
  EXPECT_EQ(f.fire().last_tick(), 3);
}

TEST(FireSpread, PBurnZeroNeverSpreads) {
  const Field f(dynamic(ascii_field({"B...", ".F..", "...."}), 0.0));
  EXPECT_EQ(arrival_rows(f), (std::vector<std::string>{"B---", "-0--", "----"}));
  EXPECT_EQ(f.fire().last_tick(), 0);
}

// p_burn 0.5 without wind on 3x3, seed 7: a cell ignites on tick k if u(7, k, c) < 1 - 0.5^n, n its
// burning neighbours. Tick 1: (1, 2) only (u = 0.0628; (1, 1) 0.5853 and (2, 1) 0.9370 stay).
// Tick 2: (1, 1) 0.5999 < 0.75, (2, 1) 0.4716 < 0.75, (0, 2) 0.0623 < 0.5; (0, 1) 0.668 >= 0.5.
// Tick 3: (1, 0) 0.0636, (2, 0) 0.0362, (0, 1) 0.3345 < 0.875. The base never burns.
TEST(FireSpread, ThreeByThreeByHand) {
  EXPECT_NEAR(fire_uniform(7, 1, 7), 0.0628, 5e-5);
  EXPECT_NEAR(fire_uniform(7, 2, 3), 0.6680, 5e-5);
  EXPECT_NEAR(fire_uniform(7, 3, 3), 0.3345, 5e-5);
  const Field f(dynamic(ascii_field({"B..", "...", "..F"}), 0.5));
  EXPECT_EQ(arrival_rows(f), (std::vector<std::string>{"B33", "322", "210"}));
}

// Alexandridis' wind factor exp(V (0.045 + 0.131 (cos theta - 1))) with V = 5, wind to E:
// cos theta is 1, 1/sqrt 2, 0, -1/sqrt 2, -1 as the neighbour lies downwind to upwind.
TEST(FireSpread, WindFactorInTheEightDirections) {
  Dynamics d;
  d.p_burn = 0.1;
  d.wind_speed = 5;
  d.wind_to = Wind::E;
  const double downwind = 0.1 * 1.2523227, diagonal = 0.1 * 1.0337105, across = 0.1 * 0.6505091,
               back_diagonal = 0.1 * 0.4093622, upwind = 0.1 * 0.3379014;
  EXPECT_NEAR(spread_probability(d, 1, 0), downwind, 1e-7);
  EXPECT_NEAR(spread_probability(d, 1, -1), diagonal, 1e-7);
  EXPECT_NEAR(spread_probability(d, 1, 1), diagonal, 1e-7);
  EXPECT_NEAR(spread_probability(d, 0, -1), across, 1e-7);
  EXPECT_NEAR(spread_probability(d, 0, 1), across, 1e-7);
  EXPECT_NEAR(spread_probability(d, -1, -1), back_diagonal, 1e-7);
  EXPECT_NEAR(spread_probability(d, -1, 1), back_diagonal, 1e-7);
  EXPECT_NEAR(spread_probability(d, -1, 0), upwind, 1e-7);
  // Each of the 8 directions puts the downwind neighbour first; N is y - 1.
  for (int w = 0; w < kWindCount; ++w) {
    d.wind_to = static_cast<Wind>(w);
    EXPECT_NEAR(spread_probability(d, kWindDx[w], kWindDy[w]), downwind, 1e-7);
    EXPECT_NEAR(spread_probability(d, -kWindDx[w], -kWindDy[w]), upwind, 1e-7);
  }
  d.wind_to = Wind::E;
  d.wind_speed = 0;
  EXPECT_EQ(spread_probability(d, -1, 1), 0.1);  // no wind: p_burn in every direction
  d.p_burn = 0.9;
  d.wind_speed = 10;
  EXPECT_EQ(spread_probability(d, 1, 0), 1.0);  // 0.9 * exp(0.45) capped at 1
}

TEST(DynamicStep, TheStepThatEndsAnEpisodeIsFollowedByNoTick) {
  const Field f(dynamic(ascii_field({"B...", "...F"}), 1.0));
  const EpisodeRecord landed = replay(f, std::vector<Action>{L});
  EXPECT_EQ(landed.final_state.tick, 0);
  EXPECT_EQ(landed.final_state.end, EpisodeEnd::Landed);
  Params one_step;
  one_step.max_steps = 1;
  const Field capped(dynamic(ascii_field({"B...", "...F"}, one_step), 1.0));
  EXPECT_EQ(replay(capped, std::vector<Action>{E}).final_state.tick, 0);
  const EpisodeRecord flown = replay(f, std::vector<Action>{E, W, L});
  EXPECT_EQ(flown.states[1].tick, 1);
  EXPECT_EQ(flown.states[2].tick, 2);
  EXPECT_EQ(flown.states[3].tick, 2);
}

// The action is resolved on the fire as it is: the UAV visits the PoI beside the fire on step 1,
// and only then does the tick after step 1 ignite the cell under it.
TEST(DynamicStep, TheActionComesBeforeTheTick) {
  const Field f(dynamic(ascii_field({"BPF.", "...."}), 1.0));
  EpisodeState s = start_episode(f);
  const StepResult r = step(f, s, E);
  EXPECT_EQ(r.event, StepEvent::Visit);
  EXPECT_EQ(r.risk, Risk::High);
  EXPECT_EQ(s.tick, 1);
  EXPECT_TRUE(burning(f, s, f.index({1, 0})));
  EXPECT_EQ(s.lost_count, 0);  // visited before its cell caught fire
}

// "B.PF": the PoI at (2, 0) would be reached on step 2, but the tick after step 1 ignites its cell.
TEST(DynamicStep, APoiIsLostOnTheTickItWouldHaveBeenReached) {
  const Field f(dynamic(ascii_field({"B.PF", "...."}), 1.0));
  const EpisodeRecord r = replay(f, std::vector<Action>{E, E});
  EXPECT_EQ(r.states[1].lost_count, 1);
  EXPECT_TRUE(r.states[1].lost.contains(0));
  EXPECT_EQ(r.results[1].event, StepEvent::Collision);  // its cell burns now
  EXPECT_EQ(r.metrics.lost, 1);
  EXPECT_EQ(r.metrics.coverage, 0);
  EXPECT_EQ(r.metrics.collisions, 1);
}

// The UAV hovers on (1, 0) while the tick after step 2 ignites it: no harm; it then flies home.
TEST(DynamicStep, TheUavUnderACellThatIgnitesIsUnharmed) {
  const Field f(dynamic(ascii_field({"B..F", "...."}), 1.0));
  const EpisodeRecord r = replay(f, std::vector<Action>{E, L, L, W, L});
  EXPECT_FALSE(burning(f, r.states[1], f.index({1, 0})));
  EXPECT_TRUE(burning(f, r.states[2], f.index({1, 0})));
  EXPECT_EQ(r.results[2].event, StepEvent::Hover);
  EXPECT_EQ(r.results[3].event, StepEvent::Blind);
  EXPECT_EQ(r.results[4].event, StepEvent::Landed);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_TRUE(r.metrics.returned);
}

// 8x2, fire at (7, 1), every 2, p_burn 1. PoIs (2, 0), (4, 0), (0, 1), all LR at the start.
// Tick 1 (after step 2) ignites (6, 0), (7, 0), (6, 1): (4, 0) is 2 from the fire, MR; N_LR = 1
// ((2, 0) was visited on step 2). Its visit on step 4 is rewarded as MR: N_LR = 1.
TEST(DynamicStep, RiskAndNlrFollowTheFireAfterATick) {
  const Field f(dynamic(ascii_field({"B.P.P...", "P......F"}), 1.0, 2));
  EXPECT_EQ(f.count(Risk::Low), 3);
  const EpisodeRecord r = replay(f, std::vector<Action>{E, E, E, E});
  EXPECT_EQ(r.states[0].unvisited_low, 3);
  EXPECT_EQ(r.results[1].event, StepEvent::Visit);
  EXPECT_EQ(r.results[1].reward, 0.5);
  EXPECT_EQ(poi_risk(f, r.states[1], 1), Risk::Low);
  EXPECT_EQ(poi_risk(f, r.states[2], 1), Risk::Moderate);
  EXPECT_EQ(r.states[2].unvisited_low, 1);
  EXPECT_EQ(r.results[3].event, StepEvent::Visit);
  EXPECT_EQ(r.results[3].risk, Risk::Moderate);
  EXPECT_EQ(r.results[3].reward, 1.0);
  EXPECT_EQ(r.metrics.visited, (std::array<int, kRiskCount>{0, 1, 1}));
  ASSERT_TRUE(r.metrics.rescue_step[static_cast<int>(Risk::Moderate)].has_value());
  EXPECT_EQ(*r.metrics.rescue_step[static_cast<int>(Risk::Moderate)], 4);
}

// 5x5, base (4, 4), fires (2, 0) and (2, 4) that never spread; a PoI at (2, 2) (4 from both). After
// the tick: N (2, 1) and S (2, 3) are 1 away, E (3, 2) and W (1, 2) 5 away: the tie goes to E.
TEST(Flee, TiesGoToTheFirstOfNESW) {
  const Field f(dynamic(ascii_field({"..F..", ".....", "..P..", ".....", "..F.B"}), 0.0, 1, true));
  const EpisodeRecord r = replay(f, std::vector<Action>{N});
  EXPECT_EQ(f.cell(poi_cell(f, r.states[1], 0)), (Cell{3, 2}));
}

TEST(Flee, AnotherPoiOrTheUavTakesTheCellAway) {
  // A PoI on (3, 2) holds E: the first PoI goes W; the second then finds (4, 2) farthest (8 > 5).
  const Field two(dynamic(ascii_field({"..F..", ".....", "..PP.", ".....", "..F.B"}), 0.0, 1, true));
  const EpisodeRecord r = replay(two, std::vector<Action>{N});
  EXPECT_EQ(two.cell(poi_cell(two, r.states[1], 0)), (Cell{1, 2}));
  EXPECT_EQ(two.cell(poi_cell(two, r.states[1], 1)), (Cell{4, 2}));
  // The UAV on (3, 2) when the tick comes: W.
  const Field one(dynamic(ascii_field({"..F..", ".....", "..P..", ".....", "..F.B"}), 0.0, 3, true));
  const EpisodeRecord u = replay(one, std::vector<Action>{N, N, W});
  EXPECT_EQ(one.cell(u.states[3].cell), (Cell{3, 2}));
  EXPECT_EQ(one.cell(poi_cell(one, u.states[3], 0)), (Cell{1, 2}));
}

TEST(Flee, APoiStaysWhenNoNeighbourIsStrictlyFarther) {
  // (2, 2) is 5 from the fire at (1, 0); N (2, 1) is 2 and W (1, 2) 4 away, E and S off the field.
  const Field f(dynamic(ascii_field({"BF.", "...", "..P"}), 0.0, 1, true));
  const EpisodeRecord r = replay(f, std::vector<Action>{S});
  EXPECT_EQ(r.states[1].tick, 1);
  EXPECT_EQ(f.cell(poi_cell(f, r.states[1], 0)), (Cell{2, 2}));
}

// The arrival-time maps of one 8x8 field for three realisations: regression goldens (the
// vectors and the independent replay check the rules themselves).
TEST(FireSpread, GoldenFireMapsForThreeSeeds) {
  Scenario s =
      ascii_field({"B.......", "........", "..F.....", "........", ".....O..", "........", "......F.", "........"});
  s.dynamics = Dynamics{};
  s.dynamics->every = 1;
  s.dynamics->p_burn = 0.3;
  s.dynamics->wind_to = Wind::SE;
  s.dynamics->wind_speed = 4;
  const std::vector<std::vector<std::string>> golden = {
      {"B45579bd", "543558ac", "4403669a", "53135578", "54224#45", "63333133", "54444203", "55655441"},
      {"B788778a", "64655679", "72024577", "63324667", "54345#85", "66545344", "97875303", "88896131"},
      {"B9654678", "43433667", "43024566", "41212356", "46232#53", "56343312", "85443102", "97553441"}};
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    s.dynamics->seed = seed;
    EXPECT_EQ(arrival_rows(Field(s)), golden[seed - 1]) << "seed " << seed;
  }
}

}  // namespace
}  // namespace farlab
