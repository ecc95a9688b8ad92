// Fleets (SPEC section 10): a fleet of one is a lone UAV to the last bit, and K UAVs step in
// order, block each other off the base, land and are lost one by one.
#include "sim/fleet.h"

#include <gtest/gtest.h>

#include <random>

#include "sim/episode_record.h"
#include "sim/fleet_record.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

using testing::ascii_field;
constexpr Action N = Action::North, E = Action::East, S = Action::South, W = Action::West, L = Action::Land;

Scenario with_fleet(Scenario s, int k) {
  s.fleet = k;
  return s;
}

Scenario spreading(Scenario s, bool flee) {
  Dynamics d;
  d.every = 2;
  d.p_burn = 0.4;
  d.seed = 5;
  d.flee = flee;
  s.dynamics = d;
  return s;
}

JointAction joint(std::initializer_list<Action> actions) {
  JointAction j{};
  std::copy(actions.begin(), actions.end(), j.begin());
  return j;
}

// The same random actions flown by a lone UAV and by a fleet of one.
void expect_fleet_of_one_is_the_lone_uav(const Field& field) {
  std::mt19937 rng(11);
  for (int run = 0; run < 30; ++run) {
    std::vector<Action> actions;
    for (int t = 0; t < 400; ++t) actions.push_back(kAllActions[rng() % (t < 200 ? 4 : kActionCount)]);
    const EpisodeRecord lone = replay(field, actions);
    std::vector<JointAction> joints;
    for (Action a : actions) joints.push_back(joint({a}));
    const FleetRecord fleet = replay_fleet(field, joints);
    ASSERT_EQ(fleet.steps(), lone.steps());
    for (int k = 0; k <= lone.steps(); ++k) {
      ASSERT_EQ(fleet.states[k].view(0), lone.states[k]) << "state " << k;
      ASSERT_EQ(fleet.metrics_after[k].fleet, lone.metrics_after[k]) << "metrics " << k;
    }
    for (int k = 0; k < lone.steps(); ++k) ASSERT_EQ(fleet.results[k].uavs[0], lone.results[k]);
    EXPECT_EQ(fleet.rescue_step, lone.rescue_step);
  }
}

const Scenario kField = ascii_field({"B.P.P", ".F..P", "P..O.", "..P.P"});

TEST(Fleet, OfOneIsTheLoneUavOnAStaticField) { expect_fleet_of_one_is_the_lone_uav(Field(kField)); }
TEST(Fleet, OfOneIsTheLoneUavOnASpreadingFire) {
  expect_fleet_of_one_is_the_lone_uav(Field(spreading(kField, false)));
}
TEST(Fleet, OfOneIsTheLoneUavWithFleeingPois) { expect_fleet_of_one_is_the_lone_uav(Field(spreading(kField, true))); }

TEST(Fleet, AllStartOnTheBaseWithFullBatteries) {
  const Field f(with_fleet(kField, 3));
  const FleetState s(f);
  ASSERT_EQ(s.size(), 3);
  for (int u = 0; u < 3; ++u) {
    EXPECT_EQ(s.uav(u).cell, f.base_index());
    EXPECT_DOUBLE_EQ(s.uav(u).battery, f.params().CE);
  }
  EXPECT_EQ(s.flying(), 3);
}

TEST(Fleet, AMoveIntoAFlyingUavsCellIsACollisionButTheBaseHoldsAny) {
  const Field f(with_fleet(ascii_field({"B...", "....", "...."}), 2));
  FleetState s(f);
  FleetStepResult r = step(f, s, joint({E, E}));  // UAV 0 to (1,0) first; UAV 1 then collides with it
  EXPECT_EQ(r.uavs[0].event, StepEvent::Blind);
  EXPECT_EQ(r.uavs[1].event, StepEvent::Collision);
  EXPECT_DOUBLE_EQ(r.uavs[1].reward, f.collision_reward());
  EXPECT_DOUBLE_EQ(s.uav(1).battery, f.params().CE - f.params().E_base - f.params().beta);
  EXPECT_EQ(s.uav(1).cell, f.base_index());
  EXPECT_EQ(s.uav(1).collisions, 1);
  r = step(f, s, joint({W, E}));  // UAV 0 back onto the base, then UAV 1 into the cell it left
  EXPECT_EQ(r.uavs[0].event, StepEvent::Blind);
  EXPECT_EQ(r.uavs[1].event, StepEvent::Blind);
  EXPECT_EQ(f.cell(s.uav(1).cell), (Cell{1, 0}));
  r = step(f, s, joint({L, W}));  // UAV 0 lands; UAV 1 joins it on the base
  EXPECT_EQ(r.uavs[0].event, StepEvent::Landed);
  EXPECT_EQ(r.uavs[1].event, StepEvent::Blind);
  EXPECT_EQ(s.flying(), 1);
}

TEST(Fleet, AVisitByAnEarlierUavCountsForTheLaterOnesInTheSameStep) {
  // UAV 0 takes the LR PoI east; UAV 1 the HR PoI west, next to the fire, paid on N_LR after it.
  Params p;
  p.nlr_floor = 0;
  p.d_mod = 2.5;
  const Field f(with_fleet(ascii_field({"........", ".FPBP...", "........", "........", ".......P"}, p), 2));
  ASSERT_EQ(f.pois()[0].risk, Risk::High);
  ASSERT_EQ(f.pois()[1].risk, Risk::Low);
  ASSERT_EQ(f.count(Risk::Low), 2);
  FleetState s(f);
  const FleetStepResult r = step(f, s, joint({E, W}));
  EXPECT_EQ(r.uavs[0].event, StepEvent::Visit);
  EXPECT_DOUBLE_EQ(r.uavs[0].reward, 0.5);
  EXPECT_EQ(r.uavs[1].event, StepEvent::Visit);
  EXPECT_DOUBLE_EQ(r.uavs[1].reward, 2.0 * 1);  // 2 N_LR with one LR PoI left
  EXPECT_EQ(s.shared().visited.size(), 2);
  EXPECT_EQ(s.shared().unvisited_low, 1);
}

TEST(Fleet, EachUavLandsOnItsOwnVisitsAndTheEpisodeEndsWithTheLast) {
  const Field f(with_fleet(ascii_field({"BP..", "P...", "...."}), 2));
  FleetRecorder rec(f);
  rec.record(joint({E, S}));  // both visit one PoI
  rec.record(joint({W, N}));
  const FleetStepResult& landing = rec.record(joint({L, S}));
  EXPECT_DOUBLE_EQ(landing.uavs[0].reward, 2.0);  // r_end = 2 x its own one visit
  EXPECT_FALSE(rec.done());
  rec.record(joint({N /* unread: UAV 0 has landed */, N}));
  const FleetStepResult& last = rec.record(joint({E, L}));
  EXPECT_FALSE(last.took_step(0));
  EXPECT_DOUBLE_EQ(last.uavs[1].reward, 2.0);
  ASSERT_TRUE(rec.done());
  const FleetRecord record = rec.finish();
  const FleetMetrics& m = record.metrics;
  EXPECT_EQ(m.fleet.steps, 5);  // the makespan in joint steps
  EXPECT_EQ(m.uavs[0].steps, 3);
  EXPECT_EQ(m.uavs[1].steps, 5);
  EXPECT_TRUE(m.fleet.returned);
  EXPECT_EQ(m.landed, 2);
  EXPECT_DOUBLE_EQ(m.fleet.coverage, 1.0);
  EXPECT_DOUBLE_EQ(m.fleet.energy, (m.uavs[0].energy + m.uavs[1].energy) / 2);
  EXPECT_EQ(record.rescuer, (std::vector<int>{0, 1}));
  EXPECT_EQ(record.rescue_step, (std::vector<int>{1, 1}));
  EXPECT_DOUBLE_EQ(m.fleet.reward, m.uavs[0].reward + m.uavs[1].reward);
}

TEST(Fleet, AUavOutOfBatteryIsLostWhereItIsAndBlocksNoMore) {
  Params p;
  p.CE = 5 * p.E_base;
  p.beta = p.E_base;
  const Field f(with_fleet(ascii_field({"BF..", "....", "...."}, p), 2));
  FleetState s(f);
  step(f, s, joint({E, N}));  // UAV 0 into the fire, UAV 1 off the field: it stays
  step(f, s, joint({E, N}));
  step(f, s, joint({S, N}));  // UAV 0 runs out on (0,1)
  EXPECT_EQ(s.uav(0).end, EpisodeEnd::BatteryExhausted);
  EXPECT_EQ(f.cell(s.uav(0).cell), (Cell{0, 1}));
  EXPECT_TRUE(s.uav(1).flying());
  const FleetStepResult r = step(f, s, joint({N, S}));
  EXPECT_FALSE(r.took_step(0));
  EXPECT_EQ(r.uavs[1].event, StepEvent::Blind);
  EXPECT_EQ(s.uav(1).cell, s.uav(0).cell);
}

TEST(Fleet, TheSafetyOfAFleetCountsEveryUavStep) {
  const Field f(with_fleet(ascii_field({"BF..", "....", "...."}), 2));
  FleetRecorder rec(f);
  rec.record(joint({E, S}));  // UAV 0 into the fire: one collision in two UAV steps
  rec.record(joint({L, E}));  // UAV 0 lands, UAV 1 to (1,1)
  const FleetRecord r = rec.finish();
  EXPECT_EQ(r.metrics.fleet.collisions, 1);
  EXPECT_DOUBLE_EQ(r.metrics.fleet.safety, 3.0 / 4.0);
}

TEST(Fleet, FleeingPoisAvoidEveryFlyingUav) {
  Scenario sc = spreading(ascii_field({"..B..", ".....", "..P..", ".....", "....F"}), true);
  sc.dynamics->p_burn = 0;  // the fire stays put; the PoI flees it on the tick after joint step 2
  const auto flee_with = [&](int k, std::initializer_list<JointAction> steps) {
    const Field f(with_fleet(sc, k));
    FleetState s(f);
    for (const JointAction& a : steps) step(f, s, a);
    return f.cell(s.shared().poi_cells[0]);
  };
  // North and west of it are as far from the fire; north wins the tie unless a UAV holds it.
  EXPECT_EQ(flee_with(1, {joint({E}), joint({E})}), (Cell{2, 1}));
  EXPECT_EQ(flee_with(2, {joint({S, E}), joint({L, E})}), (Cell{1, 2}));  // UAV 0 hovers there
}

}  // namespace
}  // namespace farlab
