#include <gtest/gtest.h>

#include <stdexcept>

#include "experiment/budget.h"
#include "experiment/job.h"
#include "experiment/plan.h"
#include "sim/generation.h"

namespace farlab::experiment {
namespace {

TEST(Budget, EpisodesSecondsAndPresets) {
  BudgetTable b;
  b.add("qlearning=200000");
  b.add("ddqn=60s");
  b.add("ddqn=5000");
  b.add("ga:paper=1.5s");
  EXPECT_EQ(b.of("qlearning", "tuned").episodes, 200000);
  EXPECT_EQ(b.of("qlearning", "tuned").seconds, 0);
  EXPECT_EQ(b.of("ddqn", "tuned").seconds, 60);
  EXPECT_EQ(b.of("ddqn", "tuned").episodes, 5000);
  EXPECT_EQ(b.of("ga", "paper").seconds, 1.5);
  EXPECT_EQ(b.of("ga", "tuned").seconds, 0);
  EXPECT_EQ(b.of("oracle", "best").episodes, 0);
  EXPECT_EQ(describe_budget(b.of("ddqn", "tuned")), "5000 episodes or 60 s");
  EXPECT_EQ(describe_budget({}), "the preset's default");
}

TEST(Budget, RejectsWhatItCannotRead) {
  for (const char* bad : {"qlearning", "=5", "qlearning=", "qlearning=-3", "qlearning=0", "qlearning=1e5",
                          "qlearning=5x", "ddqn=s", "ddqn=-1s", "ddqn=infs"}) {
    BudgetTable b;
    EXPECT_THROW(b.add(bad), std::invalid_argument) << bad;
  }
  BudgetTable twice;
  twice.add("qlearning=5");
  EXPECT_THROW(twice.add("qlearning=6"), std::invalid_argument);
}

TEST(Seeds, CountOrRange) {
  EXPECT_EQ(parse_seeds("50"), std::make_pair(std::uint64_t{1}, std::uint64_t{50}));
  EXPECT_EQ(parse_seeds("51-100"), std::make_pair(std::uint64_t{51}, std::uint64_t{100}));
  EXPECT_EQ(parse_seeds("7-7"), std::make_pair(std::uint64_t{7}, std::uint64_t{7}));
  for (const char* bad : {"0", "", "x", "5-3", "-5", "3-", "1-2-3", "1.5"})
    EXPECT_THROW(parse_seeds(bad), std::invalid_argument) << bad;
}

TEST(Planners, DefaultPresetOrTheOnesNamed) {
  PlannerRegistry registry;
  register_builtin_planners(registry);
  const auto chosen =
      choose_planners(registry, {"qlearning", "oracle"}, {"qlearning=tuned", "qlearning=paper", "oracle=priority"});
  const std::vector<PlannerChoice> expected = {{"qlearning", "tuned"}, {"qlearning", "paper"}, {"oracle", "priority"}};
  EXPECT_EQ(chosen, expected);
  EXPECT_EQ(choose_planners(registry, {"oracle"}, {}), (std::vector<PlannerChoice>{{"oracle", "best"}}));
  EXPECT_EQ(choose_planners(registry, {}, {}).size(), registry.all().size());
  EXPECT_THROW(choose_planners(registry, {"sarsa"}, {}), std::invalid_argument);
  EXPECT_THROW(choose_planners(registry, {"oracle", "oracle"}, {}), std::invalid_argument);
  EXPECT_THROW(choose_planners(registry, {"oracle"}, {"qlearning=paper"}), std::invalid_argument);
  EXPECT_THROW(choose_planners(registry, {"qlearning"}, {"qlearning=fast"}), std::invalid_argument);
  EXPECT_THROW(choose_planners(registry, {"qlearning"}, {"qlearning"}), std::invalid_argument);
}

TEST(Plan, JobsInTableOrderAndTheLargestFieldsRunFirst) {
  PlannerRegistry registry;
  register_builtin_planners(registry);
  ExperimentPlan plan;
  plan.presets = {find_preset("forest8"), find_preset("forest10")};
  plan.pois = {16, 8};
  plan.planners = choose_planners(registry, {"qlearning", "oracle"}, {});
  plan.budgets.add("qlearning=1000");
  plan.first_seed = 3;
  plan.last_seed = 4;
  const auto jobs = plan_jobs(plan);
  // forest8 (16, 8, 4) and (8, 4, 2); forest10 (16, 8, 4) and (8, 4, 0): 4 fields x 2 seeds x 2 planners.
  ASSERT_EQ(jobs.size(), 16u);
  EXPECT_EQ(jobs[0].id.key(), "forest8 16-8-4 seed 3 qlearning (tuned)");
  EXPECT_EQ(jobs[1].id.key(), "forest8 16-8-4 seed 3 oracle (best)");
  EXPECT_EQ(jobs[2].id.key(), "forest8 16-8-4 seed 4 qlearning (tuned)");
  EXPECT_EQ(jobs[4].id.key(), "forest8 8-4-2 seed 3 qlearning (tuned)");
  EXPECT_EQ(jobs[15].id.key(), "forest10 8-4-0 seed 4 oracle (best)");
  EXPECT_EQ(jobs[0].budget.episodes, 1000);
  EXPECT_EQ(jobs[1].budget.episodes, 0);
  const auto running = in_running_order(jobs);
  EXPECT_EQ(running[0].id.key(), "forest10 16-8-4 seed 3 qlearning (tuned)");
  EXPECT_EQ(running.back().id.key(), "forest8 8-4-2 seed 4 oracle (best)");
}

TEST(Job, FieldIsTheGeneratedOneAndTravelsAsJson) {
  JobSpec job;
  job.id = {"forest8", {16, 8, 4}, "", 7, "qlearning", "paper"};
  job.budget = {1234, 2.5};
  EXPECT_EQ(job_scenario(job), generate_preset_scenario(*find_preset("forest8"), {16, 8, 4}, 7));
  const JobSpec back = job_from_json(job_to_json(job));
  EXPECT_EQ(back.id, job.id);
  EXPECT_EQ(back.budget.episodes, 1234);
  EXPECT_EQ(back.budget.seconds, 2.5);
  EXPECT_FALSE(back.scenario);

  JobSpec file;
  file.id = {"", {}, "mine.json", 2, "oracle", "best"};
  file.scenario = std::make_shared<const Scenario>(generate_preset_scenario(*find_preset("forest10"), {8, 4, 0}, 1));
  const JobSpec file_back = job_from_json(job_to_json(file));
  EXPECT_EQ(file_back.id, file.id);
  ASSERT_TRUE(file_back.scenario);
  EXPECT_EQ(*file_back.scenario, *file.scenario);
  EXPECT_THROW(job_from_json(nlohmann::json{{"seed", 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace farlab::experiment
