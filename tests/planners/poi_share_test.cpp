// How the learners fly a fleet (planners/fleet/): the sweep's shares, a UAV's state on its
// share, and one learner per UAV rescuing its share.
#include "planners/fleet/poi_share_planner.h"

#include <gtest/gtest.h>

#include "planners/fleet/sweep_shares.h"
#include "sim/poi_share.h"
#include "tests/planners/builtin_values.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

using testing::ascii_field;

Scenario with_fleet(Scenario s, int k) {
  s.fleet = k;
  return s;
}

TEST(SweepShares, CutsTheBearingsAtTheWidestGapIntoRunsOfEqualSize) {
  Scenario s;
  s.width = s.height = 8;
  s.base = {0, 0};
  // Bearings from the base: 76, 0, 45, 90 and 14 degrees.
  s.pois = {{1, 4}, {5, 0}, {3, 3}, {0, 5}, {4, 1}};
  const FieldDefinition f(s);
  EXPECT_EQ(sweep_shares(f, 2), (std::vector<std::vector<int>>{{1, 2, 4}, {0, 3}}));
  EXPECT_EQ(sweep_shares(f, 3), (std::vector<std::vector<int>>{{1, 4}, {0, 2}, {3}}));
  EXPECT_EQ(sweep_shares(f, 6).back(), std::vector<int>{});
}

TEST(SweepShares, StartsAfterTheWidestGapWhereverItIs) {
  Scenario s;
  s.width = s.height = 9;
  s.base = {4, 4};
  // West (180), north-west (-135), north (-90) and east (0): the widest gap is east to west via
  // the south, 180 degrees, so the sweep starts at west.
  s.pois = {{0, 4}, {1, 1}, {4, 0}, {8, 4}};
  const FieldDefinition f(s);
  EXPECT_EQ(sweep_shares(f, 2), (std::vector<std::vector<int>>{{0, 1}, {2, 3}}));
}

TEST(PoiShare, AUavsStateOnItsShareHoldsItsPoisOnly) {
  const Field f(ascii_field({"BPP.", "....", "P..P"}));
  EpisodeState view = start_episode(f);
  view.visited.insert(0);  // this UAV took PoI 0, of another share, on its way
  view.visited.insert(1);  // another UAV took PoI 1
  view.visited.insert(2);  // this UAV took PoI 2
  view.visited_count = 2;
  view.cell = f.index({0, 2});
  const PoiShare share(share_field(f, std::vector<int>{1, 2, 3}), {1, 2, 3});
  const EpisodeState s = share.state_of(view);
  EXPECT_EQ(share.field().poi_count(), 3);
  EXPECT_TRUE(s.visited.contains(0));
  EXPECT_TRUE(s.visited.contains(1));
  EXPECT_FALSE(s.visited.contains(2));
  // As a lone flight of the share would count them: the share's PoIs visited, by any UAV.
  EXPECT_EQ(s.visited_count, 2);
  EXPECT_EQ(s.unvisited_low, 1);
  EXPECT_EQ(s.cell, view.cell);
}

TEST(PoiShare, TheShareBurnsAsTheWholeField) {
  Scenario sc = ascii_field({"B.....", "..P...", "...F..", ".P..P.", "......"});
  Dynamics d;
  d.every = 1;
  d.p_burn = 0.5;
  d.seed = 9;
  sc.dynamics = d;
  const Field f(sc);
  const auto share = share_field(f, std::vector<int>{2});
  for (int tick = 0; tick <= f.fire().last_tick(); ++tick)
    for (int c = 0; c < f.cell_count(); ++c) ASSERT_EQ(share->fire().burning(c, tick), f.fire().burning(c, tick));
}

TEST(PoiSharePlanner, EachUavLearnsAndRescuesItsShareAndEveryUavLands) {
  const auto field = std::make_shared<const Field>(
      with_fleet(ascii_field({"B.....P", ".......", "...O...", ".......", "P.....P"}), 2));
  const auto& info = testing::builtin_registry().at("qlearning");
  const auto planner = info.make(field, info.values("tuned"), 3);
  ASSERT_NE(dynamic_cast<const PoiSharePlanner*>(planner.get()), nullptr);
  planner->train({3000, 0}, {}, {});
  const FleetRecord flight = greedy_fleet_episode(*planner);
  EXPECT_DOUBLE_EQ(flight.metrics.fleet.coverage, 1.0);
  EXPECT_TRUE(flight.metrics.fleet.returned);
  EXPECT_EQ(flight.metrics.fleet.collisions, 0);
  const auto shares = planner->summary().at("poi_shares").get<std::vector<std::vector<int>>>();
  for (int u = 0; u < 2; ++u)
    for (int poi : shares[u]) EXPECT_EQ(flight.rescuer[poi], u) << "PoI " << poi;
}

// A learner that never lands: it flies north, whatever it is asked.
class NorthForEver final : public Planner {
 public:
  NorthForEver(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed)
      : Planner(std::move(field), values, seed) {}
  std::string_view name() const override { return "qlearning"; }
  void train(const TrainingBudget&, const ProgressCallback&, std::stop_token) override {}
  Action act(const Present&) const override { return Action::North; }
  CellOverlay inspect(const EpisodeState&) const override { return {}; }
  nlohmann::json save() const override { return {}; }
  void load(const nlohmann::json&) override {}
};

TEST(PoiSharePlanner, AUavWhoseShareIsDoneFliesHomeAndLands) {
  // Both PoIs east of the base: UAV 0's share is the near one, UAV 1's the far one.
  const auto field = std::make_shared<const Field>(with_fleet(ascii_field({"BP..P", "....."}), 2));
  const PoiSharePlanner planner(field, testing::values_of("qlearning", "tuned"), 1,
                                [](std::shared_ptr<const Field> share, const PlannerValues& values, std::uint64_t seed) {
                                  return std::make_unique<NorthForEver>(std::move(share), values, seed);
                                });
  FleetState state(*field);
  JointAction east_and_wait{};
  east_and_wait[0] = Action::East;
  east_and_wait[1] = Action::North;  // off the field: UAV 1 stays on the base
  step(*field, state, east_and_wait);  // UAV 0 takes its own PoI
  JointAction next = planner.act_fleet(FleetPresent(*field, state));
  EXPECT_EQ(next[0], Action::West);   // its share done: home, not its learner's north
  EXPECT_EQ(next[1], Action::North);  // a share still waiting: the learner flies it
  for (int k = 0; k < 3; ++k) step(*field, state, east_and_wait);  // UAV 0 takes the far PoI too
  ASSERT_EQ(state.shared().visited.size(), 2);
  next = planner.act_fleet(FleetPresent(*field, state));
  EXPECT_EQ(next[0], Action::West);
  EXPECT_EQ(next[1], Action::Land);  // taken by another: it lands where a lone learner would wait
}

// A learner that flies east whatever it is asked.
class EastForEver final : public Planner {
 public:
  EastForEver(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed)
      : Planner(std::move(field), values, seed) {}
  std::string_view name() const override { return "qlearning"; }
  void train(const TrainingBudget&, const ProgressCallback&, std::stop_token) override {}
  Action act(const Present&) const override { return Action::East; }
  CellOverlay inspect(const EpisodeState&) const override { return {}; }
  nlohmann::json save() const override { return {}; }
  void load(const nlohmann::json&) override {}
};

TEST(PoiSharePlanner, OnAStaticFieldAUavTurnsHomeWhileItsBatteryStillBringsItThere) {
  // A battery of about 8 steps, and PoIs 6 steps away: a learner flying on east would be lost.
  Params params;
  params.CE = 0.45;
  const auto field = std::make_shared<const Field>(with_fleet(ascii_field({"B.....P", "......P"}, params), 2));
  const PoiSharePlanner planner(field, testing::values_of("qlearning", "tuned"), 1,
                                [](std::shared_ptr<const Field> share, const PlannerValues& values, std::uint64_t seed) {
                                  return std::make_unique<EastForEver>(std::move(share), values, seed);
                                });
  const FleetRecord record = greedy_fleet_episode(planner);
  EXPECT_EQ(record.metrics.landed, 2);
}

TEST(PoiSharePlanner, ALoneFieldMakesTheLoneLearner) {
  const auto field = std::make_shared<const Field>(ascii_field({"B.P", "..."}));
  const auto planner = testing::builtin_registry().make("qlearning", field, 1);
  EXPECT_EQ(dynamic_cast<const PoiSharePlanner*>(planner.get()), nullptr);
}

}  // namespace
}  // namespace farlab
