// The way-home shield (SPEC section 11): a pocket the fire closes, a static field it leaves alone,
// and weak learners brought home on fires they never saw.
#include <gtest/gtest.h>

#include <memory>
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
  ScriptedPlanner(std::shared_ptr<const Field> field, std::vector<Action> script, bool shield)
      : Planner(std::move(field), values(shield), 1), script_(std::move(script)) {}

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

// An 8 x 2 corridor, the base at its west end, a fire source below x = 3 that burns whatever it
// touches (p_burn 1, no wind: every member is the realisation):
//   B.......
//   OOOFOOOO
// The fire takes x = 2..4 on tick 1 (after step 3) and spreads a cell a tick: from x = 3 on, the
// corridor east of it is a pocket with no way home.
std::shared_ptr<const Field> corridor(bool spreading) {
  Scenario s;
  s.width = 8;
  s.height = 2;
  s.base = {0, 0};
  s.fires = {{3, 1}};
  for (int x = 0; x < 8; ++x)
    if (x != 3) s.obstacles.push_back({x, 1});
  s.params.CE = 2.0;  // 36 blind steps
  if (spreading) s.dynamics = Dynamics{3, 1.0, Wind::E, 0.0, 5, false};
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
  const auto field = corridor(true);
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
  const auto field = corridor(true);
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

TEST(WayHomeShield, ChangesNothingOnAStaticField) {
  const auto field = corridor(false);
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
