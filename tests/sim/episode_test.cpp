#include "sim/episode.h"

#include <gtest/gtest.h>

#include "sim/trajectory.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

using testing::ascii_field;
constexpr Action N = Action::North, E = Action::East, S = Action::South, W = Action::West, L = Action::Land;

// 4x4: M*M = 16, so r_pow = -0.15/16 and r_col = -4/16.
Field small_field(Params params = {}) { return Field(ascii_field({"BF..", "....", "..O.", "...."}, params)); }

TEST(Step, BlindMoveIntoFreeCell) {
  const Field f = small_field();
  EpisodeState s = start_episode(f);
  const StepResult r = step(f, s, S);
  EXPECT_EQ(r.event, StepEvent::Blind);
  EXPECT_EQ(r.part, RewardPart::Pow);
  EXPECT_DOUBLE_EQ(r.reward, -0.009375);
  EXPECT_DOUBLE_EQ(r.energy, 0.055);
  EXPECT_EQ(f.cell(s.cell), (Cell{0, 1}));
  EXPECT_DOUBLE_EQ(s.battery, 10.0 - 0.055);
  EXPECT_FALSE(r.done());
}

TEST(Step, FlyingOutOfTheFieldStaysAndIsNoCollision) {
  const Field f = small_field();
  EpisodeState s = start_episode(f);
  const StepResult r = step(f, s, N);
  EXPECT_EQ(r.event, StepEvent::OutOfField);
  EXPECT_DOUBLE_EQ(r.reward, -0.15 / 16);
  EXPECT_EQ(s.cell, f.base_index());
  EXPECT_EQ(s.collisions, 0);
  EXPECT_EQ(step(f, s, W).event, StepEvent::OutOfField);
}

TEST(Step, CollisionWithFireStaysCostsBetaAndGoesOn) {
  const Field f = small_field();
  EpisodeState s = start_episode(f);
  const StepResult r = step(f, s, E);
  EXPECT_EQ(r.event, StepEvent::Collision);
  EXPECT_EQ(r.part, RewardPart::Col);
  EXPECT_DOUBLE_EQ(r.reward, -0.25);
  EXPECT_DOUBLE_EQ(r.energy, 0.055 + 0.055);
  EXPECT_EQ(s.cell, f.base_index());
  EXPECT_EQ(s.collisions, 1);
  EXPECT_FALSE(r.done());
}

TEST(Step, CollisionWithObstacle) {
  const Field f = small_field();
  EpisodeState s = start_episode(f);
  for (Action a : {S, S, E}) step(f, s, a);  // to (1, 2), west of the obstacle
  EXPECT_EQ(step(f, s, E).event, StepEvent::Collision);
  EXPECT_EQ(f.cell(s.cell), (Cell{1, 2}));
}

TEST(Step, TerminateOnCollisionEndsTheEpisode) {
  Params p;
  p.terminate_on_collision = true;
  const Field f = small_field(p);
  EpisodeState s = start_episode(f);
  const StepResult r = step(f, s, E);
  EXPECT_EQ(r.end, EpisodeEnd::Collision);
  EXPECT_TRUE(s.done());
}

TEST(Step, LandingOnTheBaseAtOnce) {
  const Field f = small_field();
  EpisodeState s = start_episode(f);
  const StepResult r = step(f, s, L);
  EXPECT_EQ(r.event, StepEvent::Landed);
  EXPECT_EQ(r.part, RewardPart::End);
  EXPECT_DOUBLE_EQ(r.reward, 0.0);  // Eq. 11 with nothing visited
  EXPECT_EQ(r.end, EpisodeEnd::Landed);
  EXPECT_EQ(s.steps, 1);
}

TEST(Step, LandingOffTheBaseHovers) {
  const Field f = small_field();
  EpisodeState s = start_episode(f);
  step(f, s, S);
  const StepResult r = step(f, s, L);
  EXPECT_EQ(r.event, StepEvent::Hover);
  EXPECT_EQ(r.part, RewardPart::Pow);
  EXPECT_DOUBLE_EQ(r.reward, -0.15 / 16);
  EXPECT_EQ(f.cell(s.cell), (Cell{0, 1}));
  EXPECT_FALSE(r.done());
}

TEST(Step, DyingOnTheLastStepOfBattery) {
  Params p;
  p.CE = 3 * 0.055;
  const Field f = small_field(p);
  EpisodeState s = start_episode(f);
  EXPECT_FALSE(step(f, s, S).done());
  EXPECT_FALSE(step(f, s, S).done());
  const StepResult r = step(f, s, E);
  EXPECT_EQ(r.end, EpisodeEnd::BatteryExhausted);
  MetricsTracker t(f);
  EXPECT_FALSE(t.metrics(s).returned);
  EXPECT_NEAR(t.metrics(s).energy, 0.0, 1e-12);
}

TEST(Step, LandingOnTheLastUnitOfBatteryCounts) {
  Params p;
  p.CE = 3 * 0.055;
  const Field f = small_field(p);
  EpisodeState s = start_episode(f);
  step(f, s, S);
  step(f, s, N);
  const StepResult r = step(f, s, L);
  EXPECT_EQ(r.end, EpisodeEnd::Landed);
  EXPECT_EQ(r.event, StepEvent::Landed);
}

TEST(Step, OverdrawnBatteryGivesZeroEnergy) {
  Params p;
  p.CE = 0.1;
  const Field f = small_field(p);
  EpisodeState s = start_episode(f);
  step(f, s, S);
  EXPECT_EQ(step(f, s, S).end, EpisodeEnd::BatteryExhausted);
  EXPECT_LT(s.battery, 0);
  EXPECT_EQ(MetricsTracker(f).metrics(s).energy, 0.0);
}

TEST(Step, StepCapEndsWithoutReturning) {
  Params p;
  p.max_steps = 2;
  const Field f = small_field(p);
  EpisodeState s = start_episode(f);
  EXPECT_FALSE(step(f, s, S).done());
  EXPECT_EQ(step(f, s, N).end, EpisodeEnd::StepCap);
}

TEST(Step, LandingOnTheCappedStepCounts) {
  Params p;
  p.max_steps = 3;
  const Field f = small_field(p);
  EpisodeState s = start_episode(f);
  step(f, s, S);
  step(f, s, N);
  EXPECT_EQ(step(f, s, L).end, EpisodeEnd::Landed);
}

// 8x3, base at (4, 1), one fire at (7, 1). Risks by distance to the fire (Eq. 3):
// M1 (5,1) d=2 MR, H1 (6,1) d=1 HR, H2 (7,2) d=1 HR, H3 (7,0) d=1 HR,
// M2 (5,0) d=sqrt(5) MR, L1 (1,1) d=6 LR, L2 (0,1) d=7 LR.
Scenario mixed_field(Params p = {}) { return ascii_field({".....P.P", "PP..BPPF", ".......P"}, p); }

// The whole route, with each step's reward worked out by hand (r_pow = -0.15/24, r_col = -4/24).
const std::vector<Action> kMixedRoute = {E, E, E, S, E, S, W, N, W, W, W, W, W, L, E, E, E, N, E,
                                         W, W, W, W, W, S, N, E, E, E, E, E, E, E, W, W, W, S, L};

TEST(Step, PoiRewardsFollowTheLowRiskCount) {
  const Field f(mixed_field());
  ASSERT_EQ(f.count(Risk::High), 3);
  ASSERT_EQ(f.count(Risk::Moderate), 2);
  ASSERT_EQ(f.count(Risk::Low), 2);
  const double pow = -0.15 / 24, col = -4.0 / 24;
  const std::vector<double> expected = {
      2,                                  // 1 E: M1, 1 * N_LR with N_LR = 2
      4,                                  // 2 E: H1, 2 * 2
      col,                                // 3 E: into the fire, stays
      pow,                                // 4 S
      4,                                  // 5 E: H2, 2 * 2
      pow,                                // 6 S: out of the field
      pow, pow, pow, pow, pow, pow,       // 7-12: back west past visited PoIs and the base
      0.5,                                // 13 W: L1; N_LR drops to 1
      pow,                                // 14 L off the base: hover
      pow, pow, pow, pow,                 // 15-18
      1,                                  // 19 E: M2, 1 * N_LR with N_LR = 1
      pow, pow, pow, pow, pow,            // 20-24
      0.5,                                // 25 S: L2; N_LR drops to 0
      pow, pow, pow, pow, pow, pow, pow,  // 26-32
      0,                                  // 33 E: H3 is worth 2 * 0 once no LR is left
      pow, pow, pow, pow,                 // 34-37
      14,                                 // 38 L on the base: 2 * 7 visited
  };
  ASSERT_EQ(kMixedRoute.size(), expected.size());
  EpisodeState s = start_episode(f);
  for (std::size_t i = 0; i < kMixedRoute.size(); ++i) {
    ASSERT_FALSE(s.done()) << "step " << i + 1;
    EXPECT_DOUBLE_EQ(step(f, s, kMixedRoute[i]).reward, expected[i]) << "step " << i + 1;
  }
  EXPECT_EQ(s.end, EpisodeEnd::Landed);
}

TEST(Step, NlrFloorKeepsHighRiskVisitsWorthSomething) {
  Params p;
  p.nlr_floor = 1;
  const Field f(mixed_field(p));
  EpisodeState s = start_episode(f);
  StepResult last;
  for (std::size_t i = 0; i < 33; ++i) last = step(f, s, kMixedRoute[i]);
  EXPECT_EQ(last.event, StepEvent::Visit);
  EXPECT_DOUBLE_EQ(last.reward, 2.0);  // H3: 2 * max(N_LR = 0, floor 1)
}

TEST(Metrics, MixedRouteByHand) {
  const Field f(mixed_field());
  const EpisodeRecord r = replay(f, kMixedRoute);
  const Metrics& m = r.metrics;
  EXPECT_EQ(m.steps, 38);
  EXPECT_EQ(m.collisions, 1);
  EXPECT_TRUE(m.returned);
  EXPECT_DOUBLE_EQ(m.coverage, 1.0);
  EXPECT_DOUBLE_EQ(m.safety, 37.0 / 38.0);
  // Eq. 6-7: 38 steps of E_base, 7 visits of alpha, one collision of beta.
  EXPECT_NEAR(m.energy, (10.0 - (38 * 0.055 + 7 * 0.011 + 0.055)) / 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.reward_parts.poi, 12.0);
  EXPECT_DOUBLE_EQ(m.reward_parts.end, 14.0);
  EXPECT_DOUBLE_EQ(m.reward_parts.col, -4.0 / 24);
  EXPECT_NEAR(m.reward_parts.pow, 29 * -0.15 / 24, 1e-12);
  EXPECT_NEAR(m.reward, 12.0 + 14.0 - 4.0 / 24 - 29 * 0.15 / 24, 1e-12);
  EXPECT_DOUBLE_EQ(*m.rescue_step[static_cast<int>(Risk::High)], (2 + 5 + 33) / 3.0);
  EXPECT_DOUBLE_EQ(*m.rescue_step[static_cast<int>(Risk::Moderate)], (1 + 19) / 2.0);
  EXPECT_DOUBLE_EQ(*m.rescue_step[static_cast<int>(Risk::Low)], (13 + 25) / 2.0);
  EXPECT_EQ(r.rescue_step[f.poi_at(f.index({7, 0}))], 33);
}

TEST(Metrics, EmptyEpisodeAndFieldWithoutPois) {
  const Field f(ascii_field({"B.", ".."}));
  const Metrics m = MetricsTracker(f).metrics(start_episode(f));
  EXPECT_EQ(m.coverage, 1.0);
  EXPECT_EQ(m.safety, 1.0);
  EXPECT_EQ(m.energy, 1.0);
  EXPECT_FALSE(m.rescue_step[0].has_value());
}

TEST(Metrics, SpecTrajectoryExample) {
  // SPEC section 5: E, S, W, N, L on an 8x8 field.
  const Field f(
      ascii_field({"B.......", "........", "........", "........", "........", "........", "........", "........"}));
  const EpisodeRecord r = replay(f, std::vector<Action>{E, S, W, N, L});
  EXPECT_EQ(r.cells, (std::vector<Cell>{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {0, 0}}));
  EXPECT_DOUBLE_EQ(r.metrics.energy, 0.9725);
  EXPECT_DOUBLE_EQ(r.metrics.reward, -0.009375);
  EXPECT_TRUE(r.metrics.returned);
}

TEST(Metrics, VisitOnTheLastBreathCountsAsCoverage) {
  Params p;
  p.CE = 0.055 + 0.011;  // exactly one visiting step
  const Field f(ascii_field({"BP", ".."}, p));
  const EpisodeRecord r = replay(f, std::vector<Action>{E, W});
  EXPECT_EQ(r.steps_taken(), 1u);
  EXPECT_EQ(r.final_state.end, EpisodeEnd::BatteryExhausted);
  EXPECT_DOUBLE_EQ(r.metrics.coverage, 1.0);
  EXPECT_FALSE(r.metrics.returned);
  EXPECT_DOUBLE_EQ(r.metrics.reward, 0.5);  // the LR visit; no r_end without landing
}

TEST(Field, NonSquareFieldUsesWidthTimesHeight) {
  const Field f(ascii_field({"B.F", "..."}));
  EXPECT_DOUBLE_EQ(f.blind_reward(), -0.15 / 6);
  EXPECT_DOUBLE_EQ(f.collision_reward(), -4.0 / 6);
  EXPECT_EQ(f.target(f.index({2, 1}), E), -1);
  EXPECT_EQ(f.target(f.index({2, 1}), N), f.index({2, 0}));
}

TEST(Field, RejectsInvalidScenario) {
  Scenario s = ascii_field({"B.", ".."});
  s.fires.push_back({0, 0});
  EXPECT_THROW(Field{s}, std::invalid_argument);
}

}  // namespace
}  // namespace farlab
