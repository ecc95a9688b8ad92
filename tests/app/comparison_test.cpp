#include "app/comparison.h"

#include <gtest/gtest.h>

#include <memory>

#include "planners/registry.h"
#include "sim/trajectory.h"
#include "tests/app/scripted_planner.h"

namespace farlab::app {
namespace {

using testing::small_field;

RunResult row(std::string planner, std::string preset, double coverage, double safety, double energy) {
  RunResult r;
  r.planner = std::move(planner);
  r.preset = std::move(preset);
  EpisodeRecord& episode = r.episode.emplace<EpisodeRecord>();
  episode.metrics.coverage = coverage;
  episode.metrics.safety = safety;
  episode.metrics.energy = energy;
  return r;
}

std::vector<std::string> planners_of(const Comparison& c) {
  std::vector<std::string> out;
  for (const RunResult& r : c.results()) out.push_back(r.planner + "/" + r.preset);
  return out;
}

TEST(Comparison, MeasureRunFliesTheGreedyEpisodeAndReplaysIt) {
  PlannerRegistry registry;
  register_builtin_planners(registry);
  const auto field = small_field();
  for (const char* name : {"qlearning", "oracle"}) {
    TrainingRequest request;
    request.planner = name;
    request.preset = registry.find(name)->presets.front().name;
    request.seed = 5;
    request.budget.episodes = 200;
    const auto planner = registry.make(name, field, request.seed, request.preset);
    planner->train(request.budget, {}, {});

    const RunResult r = measure_run(*planner, request, static_cast<int>(planner->records().size()), 0.5);
    EXPECT_EQ(r.planner, name);
    EXPECT_EQ(r.preset, request.preset);
    EXPECT_EQ(r.seed, 5u);
    EXPECT_EQ(r.episodes, static_cast<int>(planner->records().size()));
    EXPECT_EQ(r.train_seconds, 0.5);
    const EpisodeRecord& flown = std::get<EpisodeRecord>(r.episode);
    EXPECT_EQ(flown, greedy_episode(*planner));
    EXPECT_FALSE(flown.actions.empty());
    EXPECT_EQ(flown, replay(*field, flown.actions));  // the record is the episode flown
    EXPECT_EQ(r.summary, planner->summary());
  }
}

// On a field flying three UAVs the run's flight is the fleet's greedy flight, its metrics the fleet's.
TEST(Comparison, OnAFleetsFieldTheRunFliesTheFleet) {
  PlannerRegistry registry;
  register_builtin_planners(registry);
  Scenario s = small_field()->scenario();
  s.fleet = 3;
  const auto field = std::make_shared<const Field>(s);
  TrainingRequest request;
  request.planner = "qlearning";
  request.preset = "paper";
  request.budget.episodes = 200;
  const auto planner = registry.make("qlearning", field, 5, "paper");
  planner->train(request.budget, {}, {});
  const RunResult r = measure_run(*planner, request, 200, 0.5);
  const FleetRecord& flown = std::get<FleetRecord>(r.episode);
  EXPECT_EQ(flown, greedy_fleet_episode(*planner));
  EXPECT_EQ(flown.size(), 3);
  EXPECT_EQ(uav_count(r.episode), 3);
  EXPECT_EQ(steps_of(r.episode), flown.steps());
  EXPECT_EQ(metrics_of(r.episode), flown.metrics.fleet);
  EXPECT_EQ(uav_count(greedy_flight(*registry.make("qlearning", small_field(), 5, "paper"))), 1);
}

TEST(Comparison, TheOraclesSummarySaysWhetherItIsExact) {
  PlannerRegistry registry;
  register_builtin_planners(registry);
  const auto planner = registry.make("oracle", small_field(), 1);
  planner->train({}, {}, {});
  TrainingRequest request;
  request.planner = "oracle";
  EXPECT_TRUE(measure_run(*planner, request, 1, 0).summary.at("exact").get<bool>());
}

TEST(Comparison, ARunAgainReplacesItsRowInPlace) {
  Comparison c;
  c.add(row("qlearning", "tuned", 0.5, 1, 0.1));
  c.add(row("oracle", "exact", 1, 1, 0.3));
  c.add(row("qlearning", "paper", 0.2, 1, 0.1));
  c.add(row("qlearning", "tuned", 1, 0.9, 0.2));
  EXPECT_EQ(planners_of(c), (std::vector<std::string>{"qlearning/tuned", "oracle/exact", "qlearning/paper"}));
  EXPECT_EQ(metrics_of(c.results()[0].episode).coverage, 1);
  EXPECT_EQ(c.find("qlearning", "paper"), 2u);
  EXPECT_FALSE(c.find("ga", "paper"));
  c.clear();
  EXPECT_TRUE(c.results().empty());
}

TEST(Comparison, TheBestRowOfEachColumnIsTheHighestAndTheFirstOfEquals) {
  Comparison c;
  EXPECT_FALSE(c.best(ComparedMetric::Coverage));
  c.add(row("a", "", 0.5, 0.7, 0.2));
  c.add(row("b", "", 1.0, 0.9, 0.1));
  c.add(row("c", "", 1.0, 0.6, 0.4));
  EXPECT_EQ(c.best(ComparedMetric::Coverage), 1u);
  EXPECT_EQ(c.best(ComparedMetric::Safety), 1u);
  EXPECT_EQ(c.best(ComparedMetric::Energy), 2u);
}

TEST(RunQueue, HandsOutRequestsInTheOrderPushed) {
  RunQueue q;
  EXPECT_TRUE(q.empty());
  EXPECT_FALSE(q.next());
  for (const char* name : {"qlearning", "ddqn", "oracle"}) {
    TrainingRequest r;
    r.planner = name;
    q.push(r);
  }
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.next()->planner, "qlearning");
  EXPECT_EQ(q.next()->planner, "ddqn");
  EXPECT_EQ(q.size(), 1u);
  q.clear();
  EXPECT_TRUE(q.empty());
  EXPECT_FALSE(q.next());
}

}  // namespace
}  // namespace farlab::app
