#include "app/training_controller.h"

#include <gtest/gtest.h>

#include <chrono>
#include <initializer_list>
#include <memory>
#include <string>
#include <thread>

#include "tests/app/scripted_planner.h"

namespace farlab::app {
namespace {

using namespace std::chrono_literals;
using testing::kEndless;
using testing::ScriptedPlanner;
using testing::small_field;

TrainingRequest qlearning(int episodes) {
  TrainingRequest r;
  r.planner = "qlearning";
  r.preset = "paper";
  r.seed = 3;
  r.budget.episodes = episodes;
  return r;
}

// Updates once a millisecond until a training has ended (or failed) and been reported; every piece of news kept.
struct Updates {
  std::vector<TrainingNews> news;
  bool until_reported(TrainingController& c, const std::shared_ptr<const Field>& field, EpisodePlayer& player) {
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    while (std::chrono::steady_clock::now() < deadline) {
      news.push_back(c.update(field, player));
      if (news.back().ended || news.back().error) return true;
      std::this_thread::sleep_for(1ms);
    }
    return false;
  }
};

// A controller of the builtin planners, the field it trains on and the player it shows flights in.
class Controlled : public ::testing::Test {
 protected:
  Controlled() { register_builtin_planners(planners); }

  PlannerRegistry planners;
  TrainingController c{planners};
  const std::shared_ptr<const Field> field = small_field();
  EpisodePlayer player;
};

TEST_F(Controlled, ATrainingThatEndsIsMeasuredShownAndCompared) {
  EXPECT_FALSE(c.start(field, qlearning(300)));
  EXPECT_TRUE(c.trained_on(field));
  EXPECT_FALSE(c.trained_on(small_field())) << "another field, however alike";
  Updates u;
  ASSERT_TRUE(u.until_reported(c, field, player));
  const TrainingNews& last = u.news.back();
  EXPECT_TRUE(last.ended);
  EXPECT_FALSE(last.error);
  EXPECT_NE(last.message.find("qlearning (paper): CR"), std::string::npos) << last.message;

  EXPECT_EQ(c.curves().rows(), 300u);
  ASSERT_EQ(c.comparison().results().size(), 1u);
  const RunResult& run = c.comparison().results()[0];
  EXPECT_EQ(run.episodes, 300);
  ASSERT_FALSE(player.empty());
  EXPECT_EQ(player.source(), "qlearning (paper)");
  EXPECT_EQ(player.episode(), run.episode);
  EXPECT_EQ(player.step(), player.steps()) << "shown at its end";
  EXPECT_TRUE(c.has_planner_to_save(field));
  EXPECT_NE(c.planner_file_text().find("farlab-planner/1"), std::string::npos);

  const TrainingNews again = c.update(field, player);
  EXPECT_FALSE(again.ended) << "reported once";
  EXPECT_EQ(c.comparison().results().size(), 1u);
}

TEST_F(Controlled, ATrainingOfAnotherFieldIsNeitherShownNorCompared) {
  ASSERT_FALSE(c.start(small_field(), qlearning(200)));
  const auto edited = small_field();
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (c.state() != TrainingState::Finished && std::chrono::steady_clock::now() < deadline) {
    EXPECT_FALSE(c.update(edited, player).ended);
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_FALSE(c.update(edited, player).ended);
  EXPECT_TRUE(player.empty());
  EXPECT_TRUE(c.comparison().results().empty());
  EXPECT_FALSE(c.has_planner_to_save(edited));
}

TEST_F(Controlled, TrainingThatGoesOnWithTheEditedFieldIsShownAndComparedForIt) {
  ASSERT_FALSE(c.start(field, qlearning(100000000)));
  Scenario s = field->scenario();
  s.obstacles = {{4, 4}};
  const auto edited = std::make_shared<const Field>(std::move(s));
  c.continue_on(edited);
  std::string said;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while ((said.empty() || player.empty()) && std::chrono::steady_clock::now() < deadline) {
    const TrainingNews news = c.update(edited, player);
    if (!news.message.empty()) said = news.message;
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_TRUE(said.starts_with("qlearning goes on with the edited field after ")) << said;
  EXPECT_TRUE(said.ends_with(" episodes: carried over")) << said;
  ASSERT_FALSE(player.empty()) << "the live flight is the edited field's";
  EXPECT_EQ(&player.field(), edited.get());
  EXPECT_TRUE(c.trained_on(edited));
  c.stop();
  Updates u;
  ASSERT_TRUE(u.until_reported(c, edited, player));
  EXPECT_TRUE(u.news.back().ended);
  EXPECT_EQ(c.comparison().results().size(), 1u);
}

TEST_F(Controlled, APlayerDrivenByTheUserNoLongerFollowsTheLiveFlight) {
  ASSERT_FALSE(c.start(field, qlearning(100000000)));
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (player.empty() && std::chrono::steady_clock::now() < deadline) {
    c.update(field, player);
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_FALSE(player.empty()) << "the live greedy flight is shown";
  EXPECT_NE(player.source().find("after"), std::string::npos) << player.source();
  player.clear();
  c.follow_live(false);
  for (int i = 0; i < 400; ++i) {
    c.update(field, player);
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_TRUE(player.empty()) << "past the greedy refresh interval, still nothing loaded";
  c.stop();
  Updates u;
  ASSERT_TRUE(u.until_reported(c, field, player));
  EXPECT_EQ(player.source(), "qlearning (paper)") << "the final flight is shown all the same";
}

TEST_F(Controlled, ABadRequestIsRefusedWithItsReason) {
  TrainingRequest bad = qlearning(10);
  bad.planner = "no-such-planner";
  const std::optional<std::string> problem = c.start(small_field(), bad);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("no-such-planner"), std::string::npos) << *problem;
  EXPECT_TRUE(c.start(nullptr, qlearning(10)));
  EXPECT_EQ(c.state(), TrainingState::Idle);
}

// Scripted planners of ten trivial episodes, in this order; the one named "failing" throws in its first.
PlannerRegistry scripted_planners(std::initializer_list<std::string> names) {
  PlannerRegistry planners;
  for (const std::string& name : names) {
    const bool fail = name == "failing";
    planners.add(testing::scripted_planner(name, "lands", nullptr, fail ? 0 : kEndless));
  }
  return planners;
}

TEST(TrainingController, CompareAllTrainsEveryPlannerInTurn) {
  const PlannerRegistry planners = scripted_planners({"first", "second", "third"});
  TrainingController c(planners);
  const auto field = small_field();
  EpisodePlayer player;
  ASSERT_FALSE(c.start_all(field, 7, 5));
  EXPECT_EQ(c.queued(), 2u);
  EXPECT_EQ(c.request().budget.seconds, 5);
  EXPECT_EQ(c.request().seed, 7u);
  for (int i = 0; i < 3; ++i) {
    Updates u;
    ASSERT_TRUE(u.until_reported(c, field, player)) << "run " << i;
  }
  ASSERT_EQ(c.comparison().results().size(), 3u);
  EXPECT_EQ(c.comparison().results()[0].planner, "first");
  EXPECT_EQ(c.comparison().results()[2].planner, "third");
  EXPECT_EQ(c.queued(), 0u);
  c.field_changed();
  EXPECT_TRUE(c.comparison().results().empty());
}

TEST(TrainingController, AFailureIsReportedAndEndsTheQueue) {
  const PlannerRegistry planners = scripted_planners({"failing", "after"});
  TrainingController c(planners);
  const auto field = small_field();
  EpisodePlayer player;
  ASSERT_FALSE(c.start_all(field, 1, 5));
  Updates u;
  ASSERT_TRUE(u.until_reported(c, field, player));
  EXPECT_TRUE(u.news.back().error);
  EXPECT_EQ(u.news.back().message, "training failed: scripted failure");
  EXPECT_EQ(c.queued(), 0u);
  EXPECT_TRUE(c.comparison().results().empty());
}

TEST(TrainingController, StopForgetsTheQueue) {
  const PlannerRegistry planners = scripted_planners({"first", "second"});
  TrainingController c(planners);
  ASSERT_FALSE(c.start_all(small_field(), 1, 5));
  c.stop();
  EXPECT_EQ(c.queued(), 0u);
}

TEST_F(Controlled, HandsOverTheSessionsInspectionOnce) {
  ASSERT_FALSE(c.start(field, qlearning(50)));
  Updates u;
  ASSERT_TRUE(u.until_reported(c, field, player));
  c.request_inspection(start_episode(*field));
  EXPECT_FALSE(c.take_inspection()) << "not before the next update";
  c.update(field, player);
  const auto answer = c.take_inspection();
  ASSERT_TRUE(answer);
  EXPECT_EQ(answer->first, start_episode(*field));
  EXPECT_EQ(answer->second.value.size(), static_cast<std::size_t>(field->cell_count()));
  EXPECT_FALSE(c.take_inspection());
}

}  // namespace
}  // namespace farlab::app
