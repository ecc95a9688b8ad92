// What the network learners see and learn from beyond SPEC section 4: the input's added
// features, the mask of the moment on spreading fire, the shaping potential, fresh fires.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "planners/action_mask.h"
#include "planners/network_input.h"
#include "planners/registry.h"
#include "planners/shaping_potential.h"
#include "sim/observation.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/small_field.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

using testing::ascii_field;

// p_burn 1, a tick after every step: the fire grows one ring (Chebyshev) per step.
Scenario spreading(Scenario s, int every = 1) {
  Dynamics d;
  d.every = every;
  d.p_burn = 1.0;
  d.seed = 3;
  s.dynamics = d;
  return s;
}

std::vector<float> input_of(const NetworkInput& input, const Field& f, const EpisodeState& s) {
  std::vector<float> out(static_cast<std::size_t>(input.size()));
  input.write(Present(f, s), out);
  return out;
}

TEST(NetworkInput, StaticWithoutDistancesIsTheObservationOfSpecSection4) {
  const Field f(ascii_field({"B..P", "....", "F..P"}));
  const NetworkInput input(f, {});
  ASSERT_EQ(input.size(), observation_size(f));
  const EpisodeState s = start_episode(f);
  std::vector<float> planes(static_cast<std::size_t>(observation_size(f)));
  write_observation(Present(f, s), planes);
  EXPECT_EQ(input_of(input, f, s), planes);
}

TEST(NetworkInput, DistancesGoRoundObstaclesAndTheHomeShareIsOfTheBatteryLeft) {
  // From (3, 1): PoI 0 at (3, 0) is 1 step, PoI 1 at (2, 2) 2, home 4 (past the obstacle at (1, 1)).
  Params p;
  p.CE = 1.0;
  p.E_base = 0.05;
  const Field f(ascii_field({"B..P", ".O..", "F.P."}, p));
  const NetworkInput input(f, {.distances = true});
  const int n = f.cell_count(), planes = observation_size(f);
  ASSERT_EQ(input.size(), planes + n + 2);
  EpisodeState s = start_episode(f);
  s.cell = f.index({3, 1});
  s.battery = 0.5;
  const std::vector<float> in = input_of(input, f, s);
  EXPECT_FLOAT_EQ(in[planes + f.index({3, 0})], 1.0f / 2);
  EXPECT_FLOAT_EQ(in[planes + f.index({2, 2})], 1.0f / 3);
  EXPECT_EQ(in[planes + f.index({1, 0})], 0.0f);  // no PoI there
  EXPECT_FLOAT_EQ(in[planes + n], 1.0f / 2);      // the nearest PoI, 1 step
  // Home takes 4 * 0.05 of the 0.5 left.
  EXPECT_FLOAT_EQ(in[planes + n + 1], 0.4f);
  // A visited PoI leaves the plane.
  s.visited.insert(0);
  EXPECT_EQ(input_of(input, f, s)[planes + f.index({3, 0})], 0.0f);
}

TEST(NetworkInput, ActionFeaturesSayWhatEachActionDoesForTheNextPoiAndHome) {
  // From (3, 1), 1 step from PoI 0 at (3, 0) and 4 from home, with 0.5 of a battery of 1, 0.05 a
  // step, 0.011 more for a visit: N visits PoI 0 and gets a step closer home (3), 0.439 left:
  // 8.78 - 3 spare. E leaves the field. S to (3, 2): PoI 1 at (2, 2) is 1 away, as from here;
  // home 5 (round the obstacle), 0.45 left: 4 spare. W to (2, 1): PoI 1 1 away, home 3: 6 spare.
  Params p;
  p.CE = 1.0;
  p.E_base = 0.05;
  p.alpha = 0.011;
  const Field f(ascii_field({"B..P", ".O..", "F.P."}, p));
  const NetworkInput input(f, {.action_features = true});
  const int planes = observation_size(f);
  ASSERT_EQ(input.size(), planes + 24);
  EpisodeState s = start_episode(f);
  s.cell = f.index({3, 1});
  s.battery = 0.5;
  std::vector<float> in = input_of(input, f, s);
  const std::vector<float> expected{
      0.25f, 1,    1,    1 / (1 + 5.78f),  // N, into an LR PoI
      0,     0,    0,    -1,               // E
      0,     0,    -1,   1.0f / (1 + 4),   // S
      0,     0,    1,    1.0f / (1 + 6),   // W
      0,     0,    0,    -1,               // L off the base
      0,     0.5f, 0.5f, 1.0f / 5};        // none visited, 1 LR of 2 waits, PoI 1 and home 4 away
  for (int i = 0; i < 24; ++i) EXPECT_NEAR(in[planes + i], expected[i], 1e-5) << i;
  // With 0.28 left, N spares 4.38 - 3 steps, W 4.6 - 3, and after S home is out of reach.
  s.battery = 0.28;
  in = input_of(input, f, s);
  EXPECT_NEAR(in[planes + 3], 1 / (1 + 1.38f), 1e-5);
  EXPECT_EQ(in[planes + 11], -1.0f);
  EXPECT_NEAR(in[planes + 15], 1 / (1 + 1.6f), 1e-5);
  // PoI 0 visited: the nearest is PoI 1, 2 steps from here and 3 from (3, 0): N gets farther.
  s.visited.insert(0);
  s.visited_count = 1;
  s.unvisited_low = 0;
  in = input_of(input, f, s);
  EXPECT_EQ(in[planes + 0], 0.0f);
  EXPECT_EQ(in[planes + 1], -1.0f);
  EXPECT_EQ(std::vector<float>(in.begin() + planes + 20, in.begin() + planes + 23),
            (std::vector<float>{0.5f, 0, 1.0f / 3}));
  // On the base L may land.
  s.cell = f.base_index();
  in = input_of(input, f, s);
  EXPECT_EQ(in[planes + 19], 1.0f);
  // Without the planes: the battery fraction, then the same features.
  const NetworkInput small(f, {.planes = false, .action_features = true});
  ASSERT_EQ(small.size(), 25);
  const std::vector<float> compact = input_of(small, f, s);
  EXPECT_FLOAT_EQ(compact[0], 0.28f);
  EXPECT_EQ(std::vector<float>(compact.begin() + 1, compact.end()), std::vector<float>(in.begin() + planes, in.end()));
}

TEST(NetworkInput, ActionFeaturesTreatACellBurningAtTheMomentAsShut) {
  Params p;
  p.CE = 1.0;
  p.E_base = 0.1;
  const Field f(spreading(ascii_field({"B....P", "......", ".....F"}, p), 2));
  const NetworkInput input(f, {.action_features = true});
  const int at = observation_size(f) + 2;  // after the two time scalars
  ASSERT_EQ(input.size(), at + 24);
  EpisodeState s = start_episode(f);
  s.cell = f.index({4, 0});
  s.battery = 0.9;
  EXPECT_EQ(input_of(input, f, s)[at + 4], 0.5f);  // tick 0: E visits the PoI at (5, 0), MR 2 from the fire
  s.tick = 2;                                      // (5, 0) burns: E is shut
  const std::vector<float> in = input_of(input, f, s);
  EXPECT_EQ(std::vector<float>(in.begin() + at + 4, in.begin() + at + 8), (std::vector<float>{0, 0, 0, -1}));
}

TEST(NetworkInput, OnSpreadingFireAddsTheTimeAndDistancesAvoidTheFireOfTheMoment) {
  Params p;
  p.CE = 1.0;
  p.E_base = 0.1;
  const Field f(spreading(ascii_field({"B.....", "......", ".....F"}, p), 2));
  const NetworkInput plain(f, {}), with_distances(f, {.distances = true});
  const int planes = observation_size(f);
  ASSERT_EQ(plain.size(), planes + 2);
  ASSERT_EQ(with_distances.size(), planes + 2 + f.cell_count() + 2);
  EpisodeState s = start_episode(f);
  s.steps = 3;
  s.tick = 1;  // after step 2: (4, 1), (4, 2), (5, 1) burn too
  s.cell = f.index({5, 0});
  s.battery = 0.7;
  const std::vector<float> in = input_of(with_distances, f, s);
  EXPECT_FLOAT_EQ(in[planes], 3 / 10.0f);  // steps over the battery's 10 steps
  EXPECT_FLOAT_EQ(in[planes + 1], 0.5f);   // step 3 of a tick every 2
  // Home is 5 steps along the top row; (4, 0) does not burn yet: 5 * 0.1 of 0.7.
  EXPECT_FLOAT_EQ(in[planes + 2 + f.cell_count() + 1], static_cast<float>(0.5 / 0.7));
  // At tick 2 (4, 0) burns: the way home is shut.
  s.tick = 2;
  EXPECT_EQ(input_of(with_distances, f, s)[planes + 2 + f.cell_count() + 1], 1.0f);
}

TEST(ActionMask, OnSpreadingFireLeavesOutMovesIntoTheFireOfTheMoment) {
  const Field f(spreading(ascii_field({"B...", "....", "...F"})));
  const ActionMask mask(f, true), none(f, false);
  EpisodeState s = start_episode(f);
  s.cell = f.index({1, 1});
  EXPECT_EQ(mask.bits(Present(f, s)), mask.bits(s.cell));  // tick 0: only the source burns, not next to (1, 1)
  s.tick = 1;                                              // (2, 1), (3, 1) and (2, 2) burn: E is shut
  const auto bit = [](Action a) { return static_cast<std::uint8_t>(1u << static_cast<int>(a)); };
  EXPECT_EQ(mask.bits(Present(f, s)), bit(Action::North) | bit(Action::South) | bit(Action::West));
  EXPECT_EQ(none.bits(Present(f, s)), none.bits(s.cell));  // no masking: everything stays allowed
  s.tick = 3;  // everything but the base burns: walled in by fire, the UAV may only hover
  EXPECT_EQ(mask.bits(Present(f, s)), bit(Action::Land));
}

TEST(ShapingPotential, VisitsLessTheDistanceToTheNextPoiAndZeroAtTheEnd) {
  const Field f(ascii_field({"B..P", "....", "...P"}));
  EpisodeState s = start_episode(f);
  EXPECT_DOUBLE_EQ(shaping_potential(Present(f, s), 2.0), 2.0 * (0 - 3.0 / 12));
  s.cell = f.index({3, 0});
  s.visited.insert(0);
  s.visited_count = 1;
  EXPECT_DOUBLE_EQ(shaping_potential(Present(f, s), 2.0), 2.0 * (1 - 2.0 / 12));
  s.visited.insert(1);
  s.visited_count = 2;
  s.cell = f.index({3, 2});
  EXPECT_DOUBLE_EQ(shaping_potential(Present(f, s), 2.0), 2.0 * (2 - 5.0 / 12));  // none waits: home
  EXPECT_EQ(shaping_potential(Present(f, s), 0.0), 0.0);
  s.end = EpisodeEnd::Landed;
  EXPECT_EQ(shaping_potential(Present(f, s), 2.0), 0.0);
}

}  // namespace
}  // namespace farlab

namespace farlab {
namespace {

// The small learning field (tests/planners/small_field.h) with its fire spreading.
std::shared_ptr<const Field> spreading_small_field() {
  Scenario s = testing::small_learning_field()->scenario();
  Dynamics d;
  d.every = 4;
  d.p_burn = 0.3;
  d.seed = 5;
  s.dynamics = d;
  return std::make_shared<const Field>(std::move(s));
}

std::vector<TrainingRecord> records_of(const std::string& planner, std::shared_ptr<const Field> field, bool fresh,
                                       int episodes) {
  PlannerValues v = testing::values_of(planner);
  v.set("observation_planes", "true");  // the fire of the moment in the input
  v.set("action_features", "false");
  v.set("fresh_fire", fresh ? "true" : "false");
  auto p = testing::builtin_registry().make(std::move(field), v, 4);
  p->train({episodes, 0}, {}, {});
  return p->records();
}

bool same_flights(const std::vector<TrainingRecord>& a, const std::vector<TrainingRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].steps != b[i].steps || a[i].reward != b[i].reward) return false;
  return true;
}

TEST(FreshFire, TrainsOnOtherRealisationsOfADynamicFieldAndChangesNothingOnAStaticOne) {
  for (const auto& [planner, n] : {std::pair<std::string, int>{"ddqn", 3}, {"a2c", 16}}) {
    SCOPED_TRACE(planner);
    const auto dynamic = spreading_small_field();
    EXPECT_FALSE(same_flights(records_of(planner, dynamic, false, n), records_of(planner, dynamic, true, n)));
    EXPECT_TRUE(same_flights(records_of(planner, dynamic, true, n), records_of(planner, dynamic, true, n)));
    const auto still = testing::small_learning_field();
    EXPECT_TRUE(same_flights(records_of(planner, still, false, n), records_of(planner, still, true, n)));
  }
}

}  // namespace
}  // namespace farlab
