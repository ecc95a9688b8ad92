// sim's lockstep stepper (sim/lockstep_episodes.h): the episodes it flies are the episodes flown
// one by one, and an episode that ends is replaced in the same step by the next.
#include "sim/lockstep_episodes.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <vector>

#include "sim/fire_realisation.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

using testing::ascii_field;
constexpr Action N = Action::North, E = Action::East, S = Action::South, W = Action::West, L = Action::Land;

// A field whose episodes end within a few steps: the battery lasts 7 blind steps.
Scenario short_flights() {
  Params p;
  p.CE = 7 * p.E_base;
  return ascii_field({"B.P.", ".F..", "P..."}, p);
}

Scenario spreading(Scenario s) {
  Dynamics d;
  d.every = 1;
  d.p_burn = 0.5;
  d.seed = 3;
  s.dynamics = d;
  return s;
}

// Slot `slot`'s action on step `t`: a fixed mix of moves, landings and collisions.
Action action_of(int slot, int t) {
  constexpr Action kCycle[] = {E, S, E, N, W, L, S, E, E, W, N, L, S};
  return kCycle[(slot * 5 + t) % 13];
}

// Each slot flown one by one beside the stepper, numbering episodes by the stepper's rule.
void expect_lockstep_equals_one_by_one(const LockstepEpisodes::Worlds& worlds) {
  constexpr int kSlots = 4, kSteps = 60;
  std::vector<std::uint64_t> asked;
  LockstepEpisodes lockstep(kSlots, [&](std::uint64_t k) {
    asked.push_back(k);
    return worlds(k);
  });
  struct Alone {
    std::uint64_t episode;
    std::shared_ptr<const Field> world;
    EpisodeState state;
  };
  std::vector<Alone> alone;
  std::uint64_t next = 0;
  for (int i = 0; i < kSlots; ++i, ++next) alone.push_back({next, worlds(next), start_episode(*worlds(next))});
  int ended = 0;
  for (int t = 0; t < kSteps; ++t) {
    std::vector<Action> actions;
    for (int i = 0; i < kSlots; ++i) actions.push_back(action_of(i, t));
    lockstep.step(actions);
    for (int i = 0; i < kSlots; ++i) {
      SCOPED_TRACE(::testing::Message() << "step " << t << ", slot " << i);
      Alone& a = alone[i];
      const StepResult r = step(*a.world, a.state, actions[i]);
      ASSERT_EQ(lockstep.last(i), r);
      if (r.done()) {
        ++ended;
        ASSERT_EQ(lockstep.ended_present(i).state(), a.state);
        EXPECT_EQ(&lockstep.ended_present(i).field(), a.world.get());
        a = {next, worlds(next), start_episode(*worlds(next))};
        ++next;
      }
      ASSERT_EQ(lockstep.episode(i), a.episode);
      ASSERT_EQ(lockstep.state(i), a.state);
      EXPECT_EQ(lockstep.world(i).scenario(), a.world->scenario());
    }
  }
  EXPECT_GE(ended, 2 * kSlots) << "the episodes must end and restart for the test to show anything";
  EXPECT_EQ(lockstep.started(), next);
  std::vector<std::uint64_t> in_order(next);
  for (std::uint64_t k = 0; k < next; ++k) in_order[k] = k;
  EXPECT_EQ(asked, in_order) << "episode k's world is asked for once, in the order episodes start";
}

TEST(LockstepEpisodes, EqualTheEpisodesFlownOneByOneOnAStaticField) {
  const auto field = std::make_shared<const Field>(short_flights());
  expect_lockstep_equals_one_by_one([&](std::uint64_t) { return field; });
}

TEST(LockstepEpisodes, EqualTheEpisodesFlownOneByOneEachOnItsOwnSpreadingFire) {
  const Field field(spreading(short_flights()));
  std::map<std::uint64_t, std::shared_ptr<const Field>> realisations;
  const auto worlds = [&](std::uint64_t k) {
    auto& world = realisations[k];
    if (!world) world = std::make_shared<const Field>(fire_realisation(field, 100 + k));
    return world;
  };
  expect_lockstep_equals_one_by_one(worlds);
  // Realisations of their own: the fire must differ between some of them for the test to hold anything.
  bool differ = false;
  for (const auto& [k, world] : realisations)
    for (int cell = 0; cell < field.cell_count(); ++cell)
      differ |= world->fire().ignition_tick(cell) != realisations.at(0)->fire().ignition_tick(cell);
  EXPECT_TRUE(differ);
}

// Three slots on "B..P" over a free row: slot 1 lands at once, slots 0 and 2 fly out, back and land on step 3.
TEST(LockstepEpisodes, AnEpisodeThatEndsIsReplacedInTheSameStepOnTheBaseWithAFullBattery) {
  const auto field = std::make_shared<const Field>(ascii_field({"B..P", "...."}));
  LockstepEpisodes lockstep(3, [&](std::uint64_t) { return field; });
  const std::vector<std::vector<Action>> steps = {{E, L, E}, {W, E, W}, {L, W, L}, {L, L, L}};
  const std::vector<std::vector<std::uint64_t>> episodes = {{0, 3, 2}, {0, 3, 2}, {4, 3, 5}, {6, 7, 8}};
  for (std::size_t t = 0; t < steps.size(); ++t) {
    lockstep.step(steps[t]);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(lockstep.episode(i), episodes[t][i]) << "step " << t + 1 << ", slot " << i;
  }
  // Step 3: slot 0 landed after E, W, L and starts anew (SPEC section 2: on the base with battery CE).
  const Present ended = lockstep.ended_present(0);
  EXPECT_EQ(ended.state().steps, 1) << "step 4's episode landed at once";
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(lockstep.last(i).end, EpisodeEnd::Landed);
    const EpisodeState& s = lockstep.state(i);
    EXPECT_EQ(s.cell, field->base_index());
    EXPECT_EQ(s.battery, field->params().CE);
    EXPECT_EQ(s.steps, 0);
    EXPECT_EQ(s.tick, 0);
    EXPECT_EQ(s.visited_count, 0);
    EXPECT_EQ(s.end, EpisodeEnd::Running);
  }
  lockstep.restart();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(lockstep.episode(i), 9u + i) << "a restart numbers on";
    EXPECT_FALSE(lockstep.last(i).done());
  }
}

TEST(LockstepEpisodes, KeepsTheEndedEpisodeUntilTheNextStep) {
  const auto field = std::make_shared<const Field>(ascii_field({"BP", ".."}));
  LockstepEpisodes lockstep(1, [&](std::uint64_t) { return field; });
  for (Action a : {E, W, L}) lockstep.step(std::vector<Action>{a});
  ASSERT_TRUE(lockstep.last(0).done());
  EXPECT_EQ(lockstep.last(0).reward, 2.0) << "Eq. 11: 2 x the one PoI visited";
  const EpisodeState& ended = lockstep.ended_present(0).state();
  EXPECT_EQ(ended.steps, 3);
  EXPECT_EQ(ended.visited_count, 1);
  EXPECT_EQ(ended.end, EpisodeEnd::Landed);
  EXPECT_EQ(lockstep.state(0), start_episode(*field));
  EXPECT_EQ(lockstep.episode(0), 1u);
}

// Fleets of two (SPEC section 10), K actions per slot slot-major: each slot's fleet is the fleet
// flown alone by the joint step, and is replaced when no UAV flies.
TEST(LockstepFleets, EqualTheFleetsFlownOneByOne) {
  Scenario s = spreading(short_flights());
  s.fleet = 2;
  const auto field = std::make_shared<const Field>(s);
  constexpr int kSlots = 3, kSteps = 40;
  LockstepFleets lockstep(kSlots, [&](std::uint64_t) { return field; });
  ASSERT_EQ(lockstep.actions_per_slot(), 2);
  std::vector<FleetState> alone(kSlots, FleetState(*field));
  int ended = 0;
  for (int t = 0; t < kSteps; ++t) {
    std::vector<Action> actions;
    for (int i = 0; i < kSlots; ++i)
      for (int u = 0; u < 2; ++u) actions.push_back(action_of(2 * i + u, t));
    lockstep.step(actions);
    for (int i = 0; i < kSlots; ++i) {
      SCOPED_TRACE(::testing::Message() << "step " << t << ", slot " << i);
      const FleetStepResult r = step(*field, alone[i], JointAction{actions[2 * i], actions[2 * i + 1]});
      ASSERT_EQ(lockstep.last(i), r);
      ASSERT_EQ(lockstep.ended(i), alone[i].done());
      if (alone[i].done()) {
        ++ended;
        ASSERT_EQ(lockstep.ended_state(i), alone[i]);
        alone[i] = FleetState(*field);
      }
      ASSERT_EQ(lockstep.state(i), alone[i]);
    }
  }
  EXPECT_GE(ended, kSlots) << "the fleets must end and restart for the test to show anything";
  EXPECT_THROW(lockstep.step(std::vector<Action>(kSlots, E)), std::invalid_argument) << "K actions per slot";
}

}  // namespace
}  // namespace farlab
