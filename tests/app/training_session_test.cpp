#include "app/training_session.h"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

#include "tests/app/scripted_planner.h"

namespace farlab::app {
namespace {

using namespace std::chrono_literals;
using testing::eventually;
using testing::Gate;
using testing::kEndless;
using testing::ScriptedPlanner;
using testing::small_field;

void expect_numbered_from_one(const std::vector<TrainingRecord>& records, int count) {
  ASSERT_EQ(static_cast<int>(records.size()), count);
  for (int i = 0; i < count; ++i) ASSERT_EQ(records[i].episode, i + 1) << "record " << i;
}

// What the UI would have drawn: every snapshot's records and the greedy flights handed over.
struct Taken {
  std::vector<TrainingRecord> records;
  std::optional<FlownEpisode> greedy;
  int greedy_count = 0;
  std::vector<FieldChange> changes;
  TrainingSnapshot last;

  void take(TrainingSession& session) {
    last = session.take_snapshot();
    for (TrainingRecord& r : last.new_records) records.push_back(std::move(r));
    if (last.field_change) changes.push_back(*last.field_change);
    if (last.greedy) {
      greedy = last.greedy;
      ++greedy_count;
    }
  }
  // Takes snapshots until the session is in `state`.
  bool until(TrainingSession& session, TrainingState state) {
    return eventually([&] {
      take(session);
      return last.state == state;
    });
  }
  // Takes snapshots until `done` holds of what was taken.
  template <typename Done>
  bool until_taken(TrainingSession& session, Done done) {
    return eventually([&] {
      take(session);
      return done();
    });
  }
  // Stops the session and checks that every episode trained was handed over, numbered once.
  void stop_and_expect_every_record(TrainingSession& session) {
    session.stop();
    ASSERT_TRUE(until(session, TrainingState::Stopped));
    expect_numbered_from_one(records, last.episode);
  }
};

TrainingRequest qlearning(int episodes, std::string preset = "paper") {
  TrainingRequest r;
  r.planner = "qlearning";
  r.preset = std::move(preset);
  r.seed = 3;
  r.budget.episodes = episodes;
  return r;
}

// The builtin planners, and "gated" (waits at gate), "refusing" (gated, its load() refuses) and "failing" (throws
// after 2 episodes) scripted ones.
struct Registry {
  std::shared_ptr<Gate> gate = std::make_shared<Gate>();
  PlannerRegistry planners;

  Registry() {
    register_builtin_planners(planners);
    planners.add(testing::scripted_planner("gated", "waits for the test", gate, kEndless));
    planners.add(testing::scripted_planner("refusing", "refuses to load", gate, kEndless, true));
    planners.add(testing::scripted_planner("failing", "throws", nullptr, 2));
  }
};

TrainingRequest scripted(std::string planner, int episodes) {
  TrainingRequest r;
  r.planner = std::move(planner);
  r.budget.episodes = episodes;
  return r;
}

TEST(TrainingState, HasNames) {
  EXPECT_EQ(to_string(TrainingState::Idle), "idle");
  EXPECT_EQ(to_string(TrainingState::Paused), "paused");
  EXPECT_EQ(to_string(TrainingState::Failed), "failed");
}

TEST(TrainingSession, IsIdleWithoutAPlannerBeforeStart) {
  Registry registry;
  TrainingSession session(registry.planners);
  EXPECT_EQ(session.state(), TrainingState::Idle);
  EXPECT_EQ(session.field(), nullptr);
  EXPECT_FALSE(session.with_planner([](const Planner&) { FAIL() << "no planner to run on"; }));
  session.pause();
  session.resume();
  session.stop();
  const TrainingSnapshot s = session.take_snapshot();
  EXPECT_EQ(s.state, TrainingState::Idle);
  EXPECT_TRUE(s.new_records.empty());
  EXPECT_FALSE(s.greedy);
}

TEST(TrainingSession, TrainsToTheBudgetAndHandsOverEveryRecordAndTheGreedyFlight) {
  Registry registry;
  TrainingSession session(registry.planners);
  const auto field = small_field();
  session.start(field, qlearning(300));
  EXPECT_EQ(session.field(), field);
  Taken taken;
  ASSERT_TRUE(taken.until(session, TrainingState::Finished));
  taken.take(session);

  expect_numbered_from_one(taken.records, 300);
  EXPECT_EQ(taken.last.episode, 300);
  EXPECT_EQ(taken.last.total_episodes, 300);
  EXPECT_EQ(taken.last.extra_columns, std::vector<std::string>{"states"});
  EXPECT_GT(taken.last.seconds, 0);
  EXPECT_GT(taken.last.episodes_per_second, 0);
  EXPECT_TRUE(taken.last.error.empty());
  EXPECT_FALSE(taken.last.greedy) << "nothing newer since the last taken";
  ASSERT_TRUE(taken.greedy);
  EXPECT_EQ(session.wall_seconds(), session.wall_seconds()) << "the clock stops with training";

  bool ran = false;
  EXPECT_TRUE(session.with_planner([&](const Planner& p) {
    ran = true;
    EXPECT_EQ(p.records().size(), 300u);
    EXPECT_EQ(FlownEpisode(greedy_episode(p)), *taken.greedy) << "the last flight handed over is the trained planner's";
  }));
  EXPECT_TRUE(ran);
  session.pause();
  session.stop();
  EXPECT_EQ(session.state(), TrainingState::Finished) << "pause and stop after the end change nothing";
}

TEST(TrainingSession, SetsParametersAfterThePresetAndResolvesTheDefaultPreset) {
  Registry registry;
  TrainingSession session(registry.planners);
  TrainingRequest request = qlearning(0, "");
  request.parameters = {{"episodes", "7"}};  // the planner's own budget, as the budget gives none
  session.start(small_field(), request);
  EXPECT_EQ(session.request().preset, "tuned");
  EXPECT_EQ(session.request().parameters, request.parameters);
  Taken taken;
  ASSERT_TRUE(taken.until(session, TrainingState::Finished));
  expect_numbered_from_one(taken.records, 7);
}

TEST(TrainingSession, PausesAtAnEpisodeBoundaryUntilResumed) {
  Registry registry;
  TrainingSession session(registry.planners);
  session.start(small_field(), scripted("gated", 500));
  session.pause();
  session.pause();
  registry.gate->let_through();  // so the pause meets the first episode boundary
  Taken taken;
  ASSERT_TRUE(taken.until(session, TrainingState::Paused));
  const int episode = taken.last.episode;
  EXPECT_EQ(episode, 1);
  const double seconds = session.wall_seconds();
  std::this_thread::sleep_for(20ms);
  taken.take(session);
  EXPECT_EQ(taken.last.state, TrainingState::Paused);
  EXPECT_EQ(taken.last.episode, episode);
  EXPECT_TRUE(taken.last.new_records.empty());
  EXPECT_EQ(session.wall_seconds(), seconds) << "paused time is not training time";

  bool ran = false;
  EXPECT_TRUE(session.with_planner([&](const Planner& p) { ran = p.records().size() == 1; })) << "at once";
  EXPECT_TRUE(ran);
  session.resume();
  session.resume();
  EXPECT_NE(session.state(), TrainingState::Paused);
  ASSERT_TRUE(taken.until(session, TrainingState::Finished));
  expect_numbered_from_one(taken.records, 500);
}

TEST(TrainingSession, StopWhileTrainingKeepsWhatWasLearned) {
  Registry registry;
  TrainingSession session(registry.planners);
  session.start(small_field(), qlearning(kEndless));
  Taken taken;
  ASSERT_TRUE(eventually([&] {
    taken.take(session);
    return taken.records.size() >= 20 && taken.greedy;
  }));
  EXPECT_EQ(taken.last.state, TrainingState::Training) << "greedy flights come during training too";
  session.stop();
  session.stop();
  ASSERT_TRUE(taken.until(session, TrainingState::Stopped));
  taken.take(session);
  ASSERT_TRUE(taken.greedy);
  std::size_t learned = 0;
  EXPECT_TRUE(session.with_planner([&](const Planner& p) {
    learned = p.records().size();
    EXPECT_EQ(FlownEpisode(greedy_episode(p)), *taken.greedy);
  }));
  expect_numbered_from_one(taken.records, static_cast<int>(learned));
  EXPECT_LT(taken.last.episode, kEndless);
  session.resume();
  EXPECT_EQ(session.state(), TrainingState::Stopped);
}

TEST(TrainingSession, StopWhilePaused) {
  Registry registry;
  TrainingSession session(registry.planners);
  session.start(small_field(), scripted("gated", 500));
  session.pause();
  registry.gate->let_through();
  ASSERT_TRUE(eventually([&] { return session.state() == TrainingState::Paused; }));
  session.stop();
  Taken taken;
  ASSERT_TRUE(taken.until(session, TrainingState::Stopped));
  expect_numbered_from_one(taken.records, 1);
}

TEST(TrainingSession, ABadRequestThrowsAndLeavesTheSessionAsItWas) {
  Registry registry;
  TrainingSession session(registry.planners);
  const auto field = small_field();
  EXPECT_THROW(session.start(field, qlearning(5, "no-such-preset")), std::invalid_argument);
  EXPECT_EQ(session.state(), TrainingState::Idle);

  session.start(field, qlearning(5));
  Taken taken;
  ASSERT_TRUE(taken.until(session, TrainingState::Finished));
  const auto expect_rejected = [&](const TrainingRequest& request, const std::string& named) {
    try {
      session.start(small_field(), request);
      ADD_FAILURE() << "accepted a request naming " << named;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
    }
    EXPECT_EQ(session.state(), TrainingState::Finished);
    EXPECT_EQ(session.field(), field);
    EXPECT_EQ(session.request().budget.episodes, 5);
    EXPECT_TRUE(session.with_planner([](const Planner& p) { EXPECT_EQ(p.records().size(), 5u); }));
  };
  expect_rejected(scripted("no-such-planner", 5), "no-such-planner");
  expect_rejected(qlearning(5, "no-such-preset"), "no-such-preset");
  TrainingRequest unknown = qlearning(5);
  unknown.parameters = {{"no_such_parameter", "1"}};
  expect_rejected(unknown, "no_such_parameter");
  TrainingRequest out_of_range = qlearning(5);
  out_of_range.parameters = {{"learning_rate", "2"}};
  expect_rejected(out_of_range, "learning_rate");
  EXPECT_THROW(session.start(nullptr, qlearning(5)), std::invalid_argument);
  EXPECT_EQ(session.state(), TrainingState::Finished);
}

TEST(TrainingSession, RestartingDiscardsTheOldRun) {
  Registry registry;
  TrainingSession session(registry.planners);
  session.start(small_field(), qlearning(kEndless));
  ASSERT_TRUE(eventually([&] { return session.take_snapshot().episode >= 10; }));
  const auto field = small_field();
  session.start(field, qlearning(50));
  EXPECT_EQ(session.field(), field);
  Taken taken;
  ASSERT_TRUE(taken.until(session, TrainingState::Finished));
  expect_numbered_from_one(taken.records, 50);
  EXPECT_TRUE(session.with_planner([](const Planner& p) { EXPECT_EQ(p.records().size(), 50u); }));
}

TEST(TrainingSession, APlannerThrowingReportsFailedWithItsMessage) {
  Registry registry;
  TrainingSession session(registry.planners);
  session.start(small_field(), scripted("failing", 10));
  Taken taken;
  ASSERT_TRUE(taken.until(session, TrainingState::Failed));
  EXPECT_EQ(taken.last.error, "scripted failure");
  expect_numbered_from_one(taken.records, 2);
  EXPECT_TRUE(session.with_planner([](const Planner& p) { EXPECT_EQ(p.records().size(), 2u); }));

  session.start(small_field(), scripted("gated", 3));  // a new run forgets the failure
  registry.gate->let_through();
  ASSERT_TRUE(taken.until(session, TrainingState::Finished));
  EXPECT_TRUE(taken.last.error.empty());
}

TEST(TrainingSession, WithPlannerNeverWaitsForTraining) {
  Registry registry;
  TrainingSession session(registry.planners);
  session.start(small_field(), scripted("gated", kEndless));  // held at the gate inside its first episode
  EXPECT_FALSE(session.with_planner([](const Planner&) { FAIL() << "the planner is training"; }));
  session.pause();
  registry.gate->let_through();
  ASSERT_TRUE(eventually([&] { return session.state() == TrainingState::Paused; }));
  bool ran = false;
  EXPECT_TRUE(session.with_planner([&](const Planner& p) { ran = p.records().size() == 1; }));
  EXPECT_TRUE(ran);
  session.resume();
  const int before = session.take_snapshot().episode;
  EXPECT_TRUE(eventually([&] { return session.take_snapshot().episode > before; })) << "training goes on";
}

// The state after flying east once from the base: the inspection must be of this state, not the start.
EpisodeState moved_east(const Field& field) {
  EpisodeState at = start_episode(field);
  at.cell = field.index({1, 0});
  at.steps = 1;
  return at;
}

TEST(TrainingSession, AnInspectionAskedDuringAnEpisodeComesAtItsEnd) {
  Registry registry;
  TrainingSession session(registry.planners);
  const auto field = small_field();
  EXPECT_FALSE(session.take_snapshot().inspection);
  session.request_inspection(start_episode(*field));  // no planner: nothing to answer
  EXPECT_FALSE(session.take_snapshot().inspection);

  session.start(field, scripted("gated", kEndless));
  const EpisodeState at = moved_east(*field);
  // The planner is inside its first episode until the gate opens: the request returns at once unanswered.
  session.request_inspection(at);
  std::this_thread::sleep_for(20ms);
  EXPECT_FALSE(session.take_snapshot().inspection);
  registry.gate->let_through();
  std::optional<std::pair<EpisodeState, CellOverlay>> answer;
  ASSERT_TRUE(eventually([&] {
    answer = session.take_snapshot().inspection;
    return answer.has_value();
  }));
  EXPECT_EQ(answer->first, at);
  const CellOverlay& inspection = answer->second;
  ASSERT_EQ(inspection.value.size(), static_cast<std::size_t>(field->cell_count()));
  EXPECT_GE(inspection.value[0], 1) << "asked before the first episode, answered after one at least";
  EXPECT_EQ(inspection.greedy[static_cast<std::size_t>(at.cell)], Action::Land);
  EXPECT_FALSE(session.take_snapshot().inspection) << "handed over once";
}

TEST(TrainingSession, APausedOrEndedSessionAnswersAtOnce) {
  Registry registry;
  TrainingSession session(registry.planners);
  const auto field = small_field();
  session.start(field, scripted("gated", kEndless));
  session.pause();
  registry.gate->let_through();
  ASSERT_TRUE(eventually([&] { return session.state() == TrainingState::Paused; }));
  session.request_inspection(start_episode(*field));
  session.request_inspection(moved_east(*field));  // the first may be answered already, this one must be
  std::optional<std::pair<EpisodeState, CellOverlay>> answer;
  ASSERT_TRUE(eventually([&] {
    answer = session.take_snapshot().inspection;
    return answer && answer->first == moved_east(*field);
  }));
  EXPECT_EQ(answer->second.value[0], 1) << "paused after its first episode";
  EXPECT_EQ(session.state(), TrainingState::Paused);

  session.stop();
  ASSERT_TRUE(eventually([&] { return session.state() == TrainingState::Stopped; }));
  session.request_inspection(start_episode(*field));
  answer = session.take_snapshot().inspection;
  ASSERT_TRUE(answer) << "the snapshot right after the request answers it";
  EXPECT_EQ(answer->first, start_episode(*field));
}

// small_field with one obstacle, at `obstacle`.
std::shared_ptr<const Field> field_with_obstacle(Cell obstacle) {
  Scenario s = small_field()->scenario();
  s.obstacles = {obstacle};
  return std::make_shared<const Field>(std::move(s));
}

TEST(TrainingSession, GoingOnWhereAnObstacleMovedCarriesTheQTableOver) {
  Registry registry;
  TrainingSession session(registry.planners);
  session.start(field_with_obstacle({4, 4}), qlearning(kEndless));
  Taken taken;
  ASSERT_TRUE(taken.until_taken(session, [&] { return taken.records.size() >= 50; }));
  session.pause();
  ASSERT_TRUE(taken.until(session, TrainingState::Paused));
  nlohmann::json learned;
  ASSERT_TRUE(session.with_planner([&](const Planner& p) { learned = p.save(); }));
  ASSERT_FALSE(learned.at("q").empty());

  const std::shared_ptr<const Field> edited = field_with_obstacle({3, 4});
  session.continue_on(edited);
  ASSERT_TRUE(taken.until_taken(session, [&] { return !taken.changes.empty(); }))
      << "a paused training goes on with the field at once";
  EXPECT_EQ(taken.last.state, TrainingState::Paused) << "and stays paused";
  ASSERT_EQ(taken.changes.size(), 1u);
  EXPECT_EQ(taken.changes[0].carried, "carried over");
  EXPECT_EQ(taken.changes[0].episode, taken.last.episode);
  EXPECT_EQ(taken.last.field, edited);
  EXPECT_EQ(session.field(), edited);
  // Lent once the training thread has parked again after the change: never waited for, so asked until then.
  ASSERT_TRUE(eventually([&] {
    return session.with_planner([&](const Planner& p) {
      EXPECT_EQ(&p.field(), edited.get());
      EXPECT_EQ(p.values(), registry.planners.at("qlearning").values("paper"));
      const nlohmann::json carried = p.save();
      EXPECT_EQ(carried.at("q"), learned.at("q")) << "every state's values as learned";
      EXPECT_EQ(carried.at("epsilon"), learned.at("epsilon"));
      ASSERT_TRUE(taken.greedy);
      EXPECT_EQ(FlownEpisode(greedy_episode(p)), *taken.greedy) << "the flight shown is of the edited field";
    });
  }));

  const int before = taken.last.episode;
  session.resume();
  ASSERT_TRUE(taken.until_taken(session, [&] { return taken.last.episode >= before + 20; }));
  EXPECT_EQ(taken.last.total_episodes, kEndless) << "the budget is the one asked for, not another";
  taken.stop_and_expect_every_record(session);
}

TEST(TrainingSession, GoingOnWithANetworkPlannerThatCountsTheEpisodesItLoadedNumbersThemOnce) {
  Registry registry;
  TrainingSession session(registry.planners);
  TrainingRequest small = scripted("ddqn", kEndless);
  small.parameters = {{"hidden_units", "8"}, {"batch_size", "8"}, {"learn_start", "8"}};  // quick under TSan
  session.start(field_with_obstacle({4, 4}), small);
  Taken taken;
  ASSERT_TRUE(taken.until_taken(session, [&] { return taken.records.size() >= 3; }));
  session.continue_on(field_with_obstacle({3, 4}));
  ASSERT_TRUE(taken.until_taken(
      session, [&] { return !taken.changes.empty() && taken.last.episode >= taken.changes[0].episode + 3; }));
  EXPECT_EQ(taken.changes[0].carried, "carried over") << "the networks fit a field of the same size";
  EXPECT_EQ(taken.last.total_episodes, kEndless);
  taken.stop_and_expect_every_record(session);
}

TEST(TrainingSession, GoingOnWhereThePoisChangedStartsAfreshAndSaysWhy) {
  Registry registry;
  TrainingSession session(registry.planners);
  session.start(small_field(), qlearning(kEndless));
  Taken taken;
  ASSERT_TRUE(taken.until_taken(session, [&] { return taken.records.size() >= 20; }));
  session.pause();
  ASSERT_TRUE(taken.until(session, TrainingState::Paused));
  Scenario s = small_field()->scenario();
  s.pois[1] = {4, 3};
  const auto edited = std::make_shared<const Field>(std::move(s));
  session.continue_on(edited);
  ASSERT_TRUE(taken.until_taken(session, [&] { return !taken.changes.empty(); }));
  EXPECT_EQ(taken.changes[0].carried, "started afresh: the PoIs changed");
  // Lent once the training thread has parked again after the change: never waited for, so asked until then.
  ASSERT_TRUE(eventually([&] {
    return session.with_planner([&](const Planner& p) {
      EXPECT_EQ(&p.field(), edited.get());
      EXPECT_TRUE(p.save().at("q").empty());
    });
  }));
  session.resume();
  ASSERT_TRUE(taken.until_taken(session, [&] { return taken.last.episode >= taken.changes[0].episode + 5; }));
  taken.stop_and_expect_every_record(session);
}

TEST(TrainingSession, APlannerRefusingWhatWasSavedStartsAfreshWithItsReason) {
  Registry registry;
  TrainingSession session(registry.planners);
  session.start(small_field(), scripted("refusing", 30));
  session.continue_on(field_with_obstacle({4, 4}));
  registry.gate->let_through();
  Taken taken;
  ASSERT_TRUE(taken.until(session, TrainingState::Finished));
  ASSERT_EQ(taken.changes.size(), 1u);
  EXPECT_EQ(taken.changes[0].carried, "started afresh: scripted: refuses what it saved");
  expect_numbered_from_one(taken.records, 30);
}

TEST(TrainingSession, RequestsToGoOnCollapseIntoTheNewest) {
  Registry registry;
  TrainingSession session(registry.planners);
  session.start(small_field(), scripted("gated", 50));
  const auto newest = field_with_obstacle({2, 4});
  for (const Cell obstacle : {Cell{4, 4}, Cell{3, 4}}) session.continue_on(field_with_obstacle(obstacle));
  session.continue_on(newest);
  registry.gate->let_through();  // the first episode boundary comes after all three
  Taken taken;
  ASSERT_TRUE(taken.until(session, TrainingState::Finished));
  ASSERT_EQ(taken.changes.size(), 1u);
  EXPECT_EQ(taken.changes[0].episode, 1);
  EXPECT_EQ(taken.changes[0].carried, "carried over");
  EXPECT_EQ(session.field(), newest);
  EXPECT_EQ(taken.last.total_episodes, 50);
  expect_numbered_from_one(taken.records, 50);
  ASSERT_TRUE(session.with_planner([&](const Planner& p) { EXPECT_EQ(p.records().size(), 49u); }));
}

TEST(TrainingSession, StopWithARequestToGoOnPendingEndsOnTheOldField) {
  Registry registry;
  TrainingSession session(registry.planners);
  const auto field = small_field();
  session.start(field, scripted("gated", kEndless));
  session.continue_on(field_with_obstacle({4, 4}));
  session.stop();
  registry.gate->let_through();
  Taken taken;
  ASSERT_TRUE(taken.until(session, TrainingState::Stopped));
  EXPECT_TRUE(taken.changes.empty());
  EXPECT_TRUE(taken.records.empty());
  EXPECT_EQ(session.field(), field);
  session.continue_on(field_with_obstacle({3, 4}));
  taken.take(session);
  EXPECT_EQ(session.field(), field) << "nothing trains to go on with";
  EXPECT_FALSE(taken.last.field_change);
}

TEST(TrainingSession, DestructionWhileTrainingOrPausedStopsTheThread) {
  Registry registry;
  {
    TrainingSession session(registry.planners);
    session.start(small_field(), qlearning(kEndless));
    ASSERT_TRUE(eventually([&] { return session.take_snapshot().episode >= 5; }));
  }
  {
    TrainingSession session(registry.planners);
    session.start(small_field(), scripted("gated", 500));
    session.pause();
    registry.gate->let_through();
    ASSERT_TRUE(eventually([&] { return session.state() == TrainingState::Paused; }));
  }
}

}  // namespace
}  // namespace farlab::app
