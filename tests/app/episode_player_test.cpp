#include "app/episode_player.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "sim/fleet_record.h"
#include "sim/trajectory.h"
#include "tests/sim/ascii_field.h"

namespace farlab::app {
namespace {

using enum Action;

// A PoI east of the base and a fire south-east of it.
std::shared_ptr<const Field> small_field(Params params = {}) {
  return std::make_shared<const Field>(testing::ascii_field({"BP..", "..F.", "...."}, params));
}

// Visit the PoI, fly on, hit the fire, fly back and land: six steps, then two the episode never gets to.
const std::vector<Action> kFlight = {East, East, South, West, West, Land, East, East};
constexpr int kFlown = 6;

// The lone UAV's record the player holds.
const EpisodeRecord& lone(const EpisodePlayer& player) { return std::get<EpisodeRecord>(player.episode()); }

EpisodePlayer loaded(std::vector<Action> actions = kFlight) {
  EpisodePlayer player;
  player.load(small_field(), std::move(actions), "test flight");
  return player;
}

TEST(EpisodePlayer, StartsEmpty) {
  EpisodePlayer player;
  EXPECT_TRUE(player.empty());
  EXPECT_EQ(player.field_ptr(), nullptr);
  EXPECT_EQ(player.steps(), 0);
  EXPECT_EQ(player.step(), 0);
  EXPECT_EQ(player.cell(), Cell{});
  EXPECT_EQ(player.battery(), 0.0);
  EXPECT_EQ(player.last_result(), nullptr);
  EXPECT_FALSE(player.last_action());
  EXPECT_EQ(player.metrics_so_far(), Metrics{});
  EXPECT_EQ(lone(player).steps_taken(), 0u);
  EXPECT_EQ(player.speed(), 4.0);
  player.play();
  EXPECT_FALSE(player.playing());
  EXPECT_FALSE(player.advance(10));
}

TEST(EpisodePlayer, StateIsTheEpisodeAfterTheStepsShown) {
  EpisodePlayer player = loaded();
  const Field& field = player.field();
  EpisodeState expected = start_episode(field);
  for (int k = 0; k <= kFlown; ++k) {
    player.seek(k);
    EXPECT_EQ(player.state(), expected) << "step " << k;
    if (k < kFlown) step(field, expected, kFlight[k]);
  }
}

TEST(EpisodePlayer, LoadStartsPausedAtStepZeroAndKeepsTheActionsFlown) {
  const auto field = small_field();
  EpisodePlayer player;
  player.load(field, kFlight, "qlearning (tuned)");
  EXPECT_FALSE(player.empty());
  EXPECT_EQ(player.field_ptr(), field);
  EXPECT_EQ(&player.field(), field.get());
  EXPECT_EQ(player.source(), "qlearning (tuned)");
  EXPECT_EQ(player.step(), 0);
  EXPECT_FALSE(player.playing());
  ASSERT_EQ(player.steps(), kFlown);
  EXPECT_EQ(lone(player).actions,
            std::vector<Action>(kFlight.begin(), kFlight.begin() + kFlown));
  EXPECT_EQ(lone(player).steps_taken(), static_cast<std::size_t>(kFlown));
  EXPECT_EQ(lone(player).final_state.end, EpisodeEnd::Landed);
}

TEST(EpisodePlayer, DropsTheActionsAfterTheBatteryRunsOut) {
  Params params;
  params.CE = 3 * params.E_base;
  EpisodePlayer player;
  player.load(small_field(params), {South, South, East, East, North}, "battery");
  EXPECT_EQ(player.steps(), 3);
  EXPECT_EQ(lone(player).final_state.end, EpisodeEnd::BatteryExhausted);
  player.to_end();
  EXPECT_LE(player.battery(), kEmptyBattery);
}

TEST(EpisodePlayer, LoadWithoutFieldThrows) {
  EpisodePlayer player;
  EXPECT_THROW(player.load(nullptr, kFlight, "none"), std::invalid_argument);
  EXPECT_TRUE(player.empty());
}

TEST(EpisodePlayer, SeekIsClamped) {
  EpisodePlayer player = loaded();
  player.seek(3);
  EXPECT_EQ(player.step(), 3);
  player.seek(-5);
  EXPECT_EQ(player.step(), 0);
  player.seek(kFlown + 10);
  EXPECT_EQ(player.step(), kFlown);
}

TEST(EpisodePlayer, StepsStayInBoundsAndPause) {
  EpisodePlayer player = loaded();
  player.step_back();
  EXPECT_EQ(player.step(), 0);
  player.play();
  player.step_forward();
  EXPECT_EQ(player.step(), 1);
  EXPECT_FALSE(player.playing());
  player.play();
  player.to_end();
  EXPECT_EQ(player.step(), kFlown);
  EXPECT_FALSE(player.playing());
  player.step_forward();
  EXPECT_EQ(player.step(), kFlown);
  player.seek(3);
  player.play();
  player.step_back();
  EXPECT_EQ(player.step(), 2);
  EXPECT_FALSE(player.playing());
  player.play();
  player.to_start();
  EXPECT_EQ(player.step(), 0);
  EXPECT_FALSE(player.playing());
}

TEST(EpisodePlayer, SpeedIsClamped) {
  EpisodePlayer player;
  player.set_speed(10);
  EXPECT_EQ(player.speed(), 10.0);
  player.set_speed(0);
  EXPECT_EQ(player.speed(), 0.25);
  player.set_speed(-3);
  EXPECT_EQ(player.speed(), 0.25);
  player.set_speed(1000);
  EXPECT_EQ(player.speed(), 240.0);
  player.set_speed(std::numeric_limits<double>::infinity());
  EXPECT_EQ(player.speed(), 240.0);
  player.set_speed(std::nan(""));
  EXPECT_EQ(player.speed(), 240.0);
}

TEST(EpisodePlayer, AdvanceAccumulatesFractionsOfAStep) {
  EpisodePlayer player = loaded();
  player.play();
  // 4 steps/s for 0.1 s: 0.4, 0.8, then 1.2 steps.
  EXPECT_FALSE(player.advance(0.1));
  EXPECT_FALSE(player.advance(0.1));
  EXPECT_EQ(player.step(), 0);
  EXPECT_TRUE(player.advance(0.1));
  EXPECT_EQ(player.step(), 1);
  // Binary fractions, so the carried half step is exact: 1.5 more steps, then 0.5 + 0.5.
  player.seek(1);
  EXPECT_TRUE(player.advance(0.375));
  EXPECT_EQ(player.step(), 2);
  EXPECT_TRUE(player.advance(0.125));
  EXPECT_EQ(player.step(), 3);
  EXPECT_TRUE(player.playing());
}

TEST(EpisodePlayer, AdvanceUsesTheSpeed) {
  EpisodePlayer player = loaded();
  player.set_speed(240);
  player.play();
  EXPECT_TRUE(player.advance(1.0 / 60));  // 4 steps in a 60 Hz frame
  EXPECT_EQ(player.step(), 4);
}

TEST(EpisodePlayer, AdvanceDoesNothingWhilePausedOrForNoTime) {
  EpisodePlayer player = loaded();
  EXPECT_FALSE(player.advance(10));
  EXPECT_EQ(player.step(), 0);
  player.play();
  EXPECT_FALSE(player.advance(0));
  EXPECT_FALSE(player.advance(-1));
  EXPECT_FALSE(player.advance(std::nan("")));
  EXPECT_EQ(player.step(), 0);
  EXPECT_TRUE(player.playing());
}

TEST(EpisodePlayer, PlaybackStopsAtTheEnd) {
  EpisodePlayer player = loaded();
  player.play();
  EXPECT_TRUE(player.advance(100));
  EXPECT_EQ(player.step(), kFlown);
  EXPECT_FALSE(player.playing());
  EXPECT_FALSE(player.advance(1));
  EXPECT_EQ(player.step(), kFlown);
}

TEST(EpisodePlayer, SeekWhilePlayingKeepsPlaying) {
  EpisodePlayer player = loaded();
  player.play();
  player.seek(2);
  EXPECT_TRUE(player.playing());
  player.seek(kFlown);
  EXPECT_FALSE(player.advance(1));
  EXPECT_FALSE(player.playing());
}

TEST(EpisodePlayer, PlayAtTheEndRestarts) {
  EpisodePlayer player = loaded();
  player.to_end();
  player.play();
  EXPECT_TRUE(player.playing());
  EXPECT_EQ(player.step(), 0);
  player.seek(3);
  player.pause();
  player.play();
  EXPECT_EQ(player.step(), 3);
}

TEST(EpisodePlayer, TogglePlay) {
  EpisodePlayer player = loaded();
  player.toggle_play();
  EXPECT_TRUE(player.playing());
  player.toggle_play();
  EXPECT_FALSE(player.playing());
}

TEST(EpisodePlayer, AnEpisodeOfNoStepsStaysPaused) {
  EpisodePlayer player = loaded({});
  EXPECT_FALSE(player.empty());
  EXPECT_EQ(player.steps(), 0);
  player.play();
  EXPECT_FALSE(player.playing());
  player.to_end();
  EXPECT_EQ(player.step(), 0);
  EXPECT_EQ(player.cell(), (Cell{0, 0}));
}

TEST(EpisodePlayer, LoadAndClearKeepTheSpeed) {
  EpisodePlayer player = loaded();
  player.set_speed(30);
  player.play();
  player.seek(4);
  player.load(small_field(), {East}, "again");
  EXPECT_EQ(player.step(), 0);
  EXPECT_FALSE(player.playing());
  EXPECT_EQ(player.steps(), 1);
  EXPECT_EQ(player.source(), "again");
  EXPECT_EQ(player.speed(), 30.0);
  player.clear();
  EXPECT_TRUE(player.empty());
  EXPECT_EQ(player.steps(), 0);
  EXPECT_EQ(player.source(), "");
  EXPECT_EQ(lone(player).steps_taken(), 0u);
  EXPECT_EQ(player.speed(), 30.0);
}

TEST(EpisodePlayer, EachStepShowsWhatTheReplayDid) {
  const EpisodePlayer reference = loaded();
  const EpisodeRecord& r = lone(reference);
  EpisodePlayer player = loaded();
  const std::vector<Cell> cells = {{0, 0}, {1, 0}, {2, 0}, {2, 0}, {1, 0}, {0, 0}, {0, 0}};
  const std::vector<StepEvent> events = {StepEvent::Visit, StepEvent::Blind, StepEvent::Collision,
                                         StepEvent::Blind, StepEvent::Blind, StepEvent::Landed};
  for (int k = 0; k <= kFlown; ++k) {
    player.seek(k);
    EXPECT_EQ(player.cell(), cells[k]) << "step " << k;
    if (k == 0) {
      EXPECT_EQ(player.last_result(), nullptr);
      EXPECT_FALSE(player.last_action());
      continue;
    }
    ASSERT_NE(player.last_result(), nullptr);
    EXPECT_EQ(player.last_result()->event, events[k - 1]) << "step " << k;
    EXPECT_EQ(player.last_result()->reward, r.results[k - 1].reward) << "step " << k;
    EXPECT_EQ(player.last_action(), kFlight[k - 1]) << "step " << k;
  }
}

TEST(EpisodePlayer, BatteryDropsByEachStepsEnergy) {
  EpisodePlayer player = loaded();
  const Params p;
  // Eq. 7 per step: a visit, two blind steps around a collision, two blind steps home and the landing.
  const std::vector<double> energy = {p.E_base + p.alpha, p.E_base, p.E_base + p.beta, p.E_base, p.E_base, p.E_base};
  double battery = p.CE;
  EXPECT_EQ(player.battery(), battery);
  for (int k = 1; k <= kFlown; ++k) {
    player.step_forward();
    battery -= energy[k - 1];  // Eq. 6, in sim's order of operations: equal to the last bit
    EXPECT_EQ(player.last_result()->energy, energy[k - 1]) << "step " << k;
    EXPECT_EQ(player.battery(), battery) << "step " << k;
  }
  EXPECT_EQ(player.battery(), lone(player).final_state.battery);
}

TEST(EpisodePlayer, MetricsSoFarMatchAReplayOfTheStepsShown) {
  const auto field = small_field();
  EpisodePlayer player;
  player.load(field, kFlight, "test flight");
  EXPECT_EQ(player.metrics_so_far(), MetricsTracker(*field).metrics(start_episode(*field)));
  EXPECT_EQ(player.metrics_so_far(), replay(*field, {}).metrics);
  for (int k = 1; k <= kFlown; ++k) {
    player.seek(k);
    EXPECT_EQ(player.metrics_so_far(), replay(*field, std::span(kFlight).first(k)).metrics) << "step " << k;
  }
  EXPECT_EQ(player.metrics_so_far(), replay(*field, kFlight).metrics);
  EXPECT_EQ(player.metrics_so_far(), lone(player).metrics);
  EXPECT_TRUE(player.metrics_so_far().returned);
  EXPECT_EQ(player.metrics_so_far().collisions, 1);
}

// Two UAVs (SPEC section 10): UAV 0 visits the PoI and lands after three joint steps, UAV 1 flies
// south and back and lands after four. The player steps and scrubs the joint steps, each UAV's
// cell, battery and state as the record has them.
TEST(EpisodePlayer, PlaysAFleetsJointStepsUavByUav) {
  Scenario s = testing::ascii_field({"BP..", "..F.", "...."});
  s.fleet = 2;
  const auto field = std::make_shared<const Field>(s);
  std::vector<JointAction> flight(4);
  flight[0][0] = East, flight[0][1] = South;
  flight[1][0] = West, flight[1][1] = South;
  flight[2][0] = Land, flight[2][1] = North;
  flight[3][1] = North;  // UAV 1 back on the base; UAV 0's entry is not read
  flight.push_back(JointAction{});
  flight[4][1] = Land;
  const FleetRecord record = replay_fleet(*field, flight);
  ASSERT_EQ(record.steps(), 5);
  EpisodePlayer player;
  player.load(field, record, "fleet flight");
  EXPECT_EQ(player.uavs(), 2);
  EXPECT_EQ(player.steps(), 5);
  EXPECT_EQ(player.cell(0), (Cell{0, 0}));
  EXPECT_EQ(player.cell(1), (Cell{0, 0}));
  EXPECT_EQ(player.last_result(0), nullptr);

  player.step_forward();
  EXPECT_EQ(player.cell(0), (Cell{1, 0}));
  EXPECT_EQ(player.cell(1), (Cell{0, 1}));
  EXPECT_EQ(player.last_result(0)->event, StepEvent::Visit);
  EXPECT_EQ(player.last_action(1), South);
  EXPECT_EQ(player.battery(1), record.states[1].uav(1).battery);
  EXPECT_LT(player.battery(0), player.battery(1)) << "the visit's extra energy is UAV 0's alone";

  player.seek(3);
  EXPECT_EQ(player.end(0), EpisodeEnd::Landed);
  EXPECT_EQ(player.end(1), EpisodeEnd::Running);
  EXPECT_EQ(player.cell(1), (Cell{0, 1}));
  player.step_forward();
  EXPECT_EQ(player.last_result(0), nullptr) << "a landed UAV takes no step";
  EXPECT_FALSE(player.last_action(0));
  EXPECT_EQ(player.last_action(1), North);
  EXPECT_EQ(player.metrics_so_far(), record.metrics_after[4].fleet);
  EXPECT_EQ(player.state().visited_count, record.states[4].view(0).visited_count);

  player.to_end();
  EXPECT_EQ(player.end(1), EpisodeEnd::Landed);
  EXPECT_EQ(player.metrics_so_far(), record.metrics.fleet);
  EXPECT_TRUE(player.metrics_so_far().returned);
  EXPECT_EQ(std::get<FleetRecord>(player.episode()), record);
  player.step_back();
  EXPECT_EQ(player.step(), 4);
}

}  // namespace
}  // namespace farlab::app
