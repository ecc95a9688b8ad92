// The way-home shield (SPEC section 11): a pocket the fire closes, a gamble a per-step risk would
// take, the most robust way home when none holds, a static field it leaves alone, and weak
// learners brought home on fires they never saw.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <vector>

#include "planners/qlearning/qlearning_planner.h"
#include "planners/way_home.h"
#include "planners/way_home_shield.h"
#include "sim/fire_realisation.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/dynamic_forest8.h"

namespace farlab {
namespace {

// A policy that knows nothing of fire: its actions by step number, then hovering.
class ScriptedPlanner final : public Planner {
 public:
  ScriptedPlanner(std::shared_ptr<const Field> field, std::vector<Action> script, bool shield, std::uint64_t seed = 1)
      : Planner(std::move(field), values(shield), seed), script_(std::move(script)) {}

  std::string_view name() const override { return "scripted"; }
  void train(const TrainingBudget&, const ProgressCallback&, std::stop_token) override {}
  Action act(const Present& present) const override {
    const auto at = static_cast<std::size_t>(present.state().steps);
    return at < script_.size() ? script_[at] : Action::Land;
  }
  CellOverlay inspect(const EpisodeState&) const override { return {}; }
  nlohmann::json save() const override { return {}; }
  void load(const nlohmann::json&) override {}

 private:
  // The shield's parameters alone: every planner's spec ends with them.
  static PlannerValues values(bool shield) {
    PlannerValues v("scripted", "", std::make_shared<const ParameterSpecs>(shield_parameter_specs()));
    v.set("shield", ParameterValue(shield));
    return v;
  }

  std::vector<Action> script_;
};

// An 8 x 2 corridor, the base at its west end, a fire source below x = 3, a tick every 3 steps,
// no wind:
//   B.......
//   OOOFOOOO
// With p_burn 1 every member is the realisation: the fire takes x = 2..4 on tick 1 (after step 3)
// and spreads a cell a tick, and from x = 3 on the corridor east of it is a pocket with no way
// home. With p_burn p, each of x = 2..4 ignites on a tick with chance p while x = 3 below burns
// alone. Without p_burn the fire does not spread. `fire_x` moves the source along the corridor.
std::shared_ptr<const Field> corridor(std::optional<double> p_burn, std::uint64_t fire_seed = 5, int fire_x = 3) {
  Scenario s;
  s.width = 8;
  s.height = 2;
  s.base = {0, 0};
  s.fires = {{fire_x, 1}};
  for (int x = 0; x < 8; ++x)
    if (x != fire_x) s.obstacles.push_back({x, 1});
  s.params.CE = 2.0;  // 36 blind steps
  if (p_burn) s.dynamics = Dynamics{3, *p_burn, Wind::E, 0.0, fire_seed, false};
  return std::make_shared<const Field>(std::move(s));
}

// East to the corridor's end, back, and land.
std::vector<Action> into_the_pocket() {
  std::vector<Action> script;
  for (int step = 0; step < 15; ++step)
    script.push_back(step < 7 ? Action::East : step < 14 ? Action::West : Action::Land);
  return script;
}

TEST(WayHomeShield, TurnsBackBeforeThePocketClosesAndLands) {
  const auto field = corridor(1.0);
  const ScriptedPlanner unshielded(field, into_the_pocket(), false);
  const EpisodeRecord lost = greedy_episode(unshielded);
  EXPECT_FALSE(lost.metrics.returned) << "the pocket closes behind the UAV in every realisation";
  EXPECT_TRUE(lost.shielded.empty());

  const ScriptedPlanner shielded(field, into_the_pocket(), true);
  const EpisodeRecord home = greedy_episode(shielded);
  EXPECT_TRUE(home.metrics.returned);
  // Step 3 would enter x = 3 just before tick 1 cuts it off: the shield flies back west instead.
  ASSERT_FALSE(home.shielded.empty());
  EXPECT_EQ(home.shielded.front(), 3);
  EXPECT_EQ(home.actions[2], Action::West);
  for (int step : home.shielded) EXPECT_NE(home.cells[static_cast<std::size_t>(step)].x, 3) << step;
}

// The count behind the decision: from the present after step 2 the move east keeps a way home in
// no member, the move west in all of them.
TEST(WayHomeShield, CountsTheMembersInWhichTheWayHomeHolds) {
  const auto field = corridor(1.0);
  const EpisodeRecord start = replay(*field, std::vector<Action>{Action::East, Action::East});
  const Present present(*field, start.final_state);
  const ShieldParams params;
  const Forecast forecast = forecast_fire(present, shield_forecast(present, params, 1));
  const WayHome home(present, forecast);
  EXPECT_EQ(home.count(Action::East).holds, 0);
  EXPECT_FALSE(home.keeps(Action::East, 1));
  EXPECT_EQ(home.count(Action::West).holds, params.shield_members);
  EXPECT_TRUE(home.keeps(Action::West, 0));
  // Back west at step 3, home at 4, landed at 5 in every member.
  EXPECT_EQ(home.count(Action::West).landing_steps, 5L * params.shield_members);
  EXPECT_EQ(shield_action(present, Action::East, params, 1).action, Action::West);
}

// A UAV of a fleet may be held a step by another in its way home. With the source below x = 2,
// tick 1 (after step 3) takes x = 1..3: from x = 1 after step 1, East to x = 2 keeps its way home
// (West at step 3, home before the tick), but not if the UAV is held there a step first; West
// lands on the base, which no UAV holds up.
TEST(WayHomeShield, AUavHeldAStepNeedsAWayHomeThatWaits) {
  const auto field = corridor(1.0, 5, 2);
  const EpisodeRecord start = replay(*field, std::vector<Action>{Action::East});
  const Present present(*field, start.final_state);
  const ShieldParams params;
  const Forecast forecast = forecast_fire(present, shield_forecast(present, params, 1));
  const WayHome free(present, forecast), held(present, forecast, 1);
  EXPECT_EQ(free.count(Action::East).holds, params.shield_members);
  EXPECT_EQ(held.count(Action::East).holds, 0);
  EXPECT_EQ(held.count(Action::West).holds, params.shield_members);
  EXPECT_EQ(shield_action(present, Action::East, params, 1).action, Action::East);
  EXPECT_EQ(shield_action(present, Action::East, params, 1, {1, {}}).action, Action::West);
}

// In a fleet the shield judges each action as the UAV flies it after giving way, and returns
// that. After two moves east on the corridor, west is the only way home, but another UAV holds
// x = 1: the move west is flown as a wait. The shield returns a wait, never the move it could not fly.
TEST(WayHomeShield, JudgesEachActionAsTheFleetFliesIt) {
  const auto field = corridor(1.0);
  const EpisodeRecord start = replay(*field, std::vector<Action>{Action::East, Action::East});
  const Present present(*field, start.final_state);
  const ShieldParams params;
  const FleetTraffic west_held{0, [](Action a) { return a == Action::West ? Action::Land : a; }};
  EXPECT_EQ(shield_action(present, Action::East, params, 1).action, Action::West);
  const ShieldedAction shielded = shield_action(present, Action::East, params, 1, west_held);
  EXPECT_TRUE(shielded.overrode);
  EXPECT_NE(shielded.action, Action::West);
  EXPECT_NE(shielded.action, Action::East);
  // A policy's move flown as a wait that keeps the way home stands as that wait.
  const FleetTraffic east_held{0, [](Action a) { return a == Action::East ? Action::Land : a; }};
  EXPECT_EQ(shield_action(present, Action::East, params, 1, east_held).action, Action::Land);
  EXPECT_FALSE(shield_action(present, Action::East, params, 1, east_held).overrode);
}

// A 1 % gamble at a step is lost on 1 % of the fires, and a flight meets many steps. With p_burn
// 0.01, the step into x = 3 just before tick 1 keeps a way home in 99 of the 100 members of
// the forecast of planner seed 2: a test of 1 % at each step lets it pass. Realisation 31 is the
// 1 %: x = 2 ignites on tick 1, and a UAV at x = 3 has no way home left (the unshielded flight
// is lost). The flight's risk shared among the 11 ticks its battery reaches lets no member lose
// the way home: the shield turns back at step 3, and the flight lands.
TEST(WayHomeShield, TakesNoGambleThatARiskPerStepWouldTake) {
  const auto field = corridor(0.01, 31);
  ASSERT_EQ(field->fire().ignition_tick(field->index({2, 0})), 1);
  const EpisodeRecord start = replay(*field, std::vector<Action>{Action::East, Action::East});
  const Present present(*field, start.final_state);
  const ShieldParams params;
  const Forecast forecast = forecast_fire(present, shield_forecast(present, params, 2));
  const WayHome home(present, forecast);
  EXPECT_EQ(home.count(Action::East).holds, 99);
  EXPECT_TRUE(home.keeps(Action::East, 1));
  EXPECT_EQ(forecast.ticks(), 11);
  EXPECT_EQ(members_allowed_to_close(params, forecast), 0);

  EXPECT_FALSE(greedy_episode(ScriptedPlanner(field, into_the_pocket(), false, 2)).metrics.returned);
  const EpisodeRecord shielded = greedy_episode(ScriptedPlanner(field, into_the_pocket(), true, 2));
  EXPECT_TRUE(shielded.metrics.returned);
  ASSERT_FALSE(shielded.shielded.empty());
  EXPECT_EQ(shielded.shielded.front(), 3);
}

// shield_risk is a flight's: floor(risk * members / ticks ahead) members may lose the way home at a
// step, all the risk when no tick is ahead.
TEST(WayHomeShield, SharesTheFlightsRiskAmongTheTicksAhead) {
  const auto field = corridor(0.01);
  const EpisodeState at_start = start_episode(*field);  // a Present holds the state by reference
  const Present start(*field, at_start);
  ShieldParams params;
  params.shield_members = 1000;
  EXPECT_EQ(members_allowed_to_close(params, forecast_fire(start, {1000, 5, 1})), 2);
  EXPECT_EQ(members_allowed_to_close(params, forecast_fire(start, {1000, 11, 1})), 0);
  EXPECT_EQ(members_allowed_to_close(params, forecast_fire(start, {1000, 0, 1})), 10);
}

// When no action keeps a way home in 1 - shield_risk of the members, the shield flies the one that
// keeps it in the most, not the policy's. With p_burn 0.2 on realisation 4, a UAV flown (without
// a shield) to x = 5 by tick 1 finds x = 2..4 unburnt; before tick 2 the way home holds in 62 of
// 100 members by the west and in 44 by the east, its policy's way. West it lands; east and back,
// as its policy would, it is lost.
TEST(WayHomeShield, FliesTheMostRobustWayHomeWhenNoneHolds) {
  const auto field = corridor(0.2, 4);
  const std::vector<Action> out(5, Action::East);
  const EpisodeRecord there = replay(*field, out);
  const Present present(*field, there.final_state);
  const ShieldParams params;
  const Forecast forecast = forecast_fire(present, shield_forecast(present, params, 1));
  const WayHome home(present, forecast);
  EXPECT_EQ(home.count(Action::West).holds, 62);
  EXPECT_EQ(home.count(Action::East).holds, 44);
  for (Action a : {Action::North, Action::South, Action::Land}) EXPECT_LT(home.count(a).holds, 62);
  const ShieldedAction shielded = shield_action(present, Action::East, params, 1);
  EXPECT_EQ(shielded.action, Action::West);
  EXPECT_TRUE(shielded.overrode);

  std::vector<Action> west = out, east = out;
  west.insert(west.end(), 5, Action::West);
  west.push_back(Action::Land);
  east.insert(east.end(), 2, Action::East);
  east.insert(east.end(), 7, Action::West);
  east.push_back(Action::Land);
  EXPECT_TRUE(replay(*field, west).metrics.returned);
  EXPECT_FALSE(replay(*field, east).metrics.returned);
}

TEST(WayHomeShield, ChangesNothingOnAStaticField) {
  const auto field = corridor(std::nullopt);
  const EpisodeRecord shielded = greedy_episode(ScriptedPlanner(field, into_the_pocket(), true));
  EXPECT_EQ(shielded, greedy_episode(ScriptedPlanner(field, into_the_pocket(), false)));
  EXPECT_TRUE(shielded.shielded.empty());
  EXPECT_TRUE(shielded.metrics.returned);
}

// A Q-learner trained briefly on its own fire is flown on fires it never saw: with its shield it
// comes home on nearly every flight, without it on few.
TEST(WayHomeShield, BringsAWeakLearnerHomeOnUnseenFires) {
  int flights = 0, landed_on = 0, landed_off = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto field = testing::forest8_fire(16, seed);
    const PlannerValues on = testing::values_of("qlearning", "tuned");
    const PlannerValues off = testing::with(on, {{"shield", "false"}});
    QLearningPlanner shielded(field, on, seed), unshielded(field, off, seed);
    shielded.train({200, 0}, {}, {});
    unshielded.train({200, 0}, {}, {});
    for (std::uint64_t k = 1; k <= 10; ++k) {
      const Field world = fire_realisation(*field, field->scenario().dynamics->seed + k);
      ++flights;
      landed_on += greedy_episode(shielded, world).metrics.returned;
      landed_off += greedy_episode(unshielded, world).metrics.returned;
    }
  }
  std::printf("landed on unseen fires: %d of %d with the shield, %d without\n", landed_on, flights, landed_off);
  EXPECT_GE(landed_on, flights * 95 / 100);
  EXPECT_GE(landed_on - landed_off, flights / 4);
}

}  // namespace
}  // namespace farlab
