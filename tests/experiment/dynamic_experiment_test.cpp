#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/job.h"
#include "experiment/plan.h"
#include "experiment/table4.h"
#include "tests/experiment/dynamic_records.h"
#include "tests/headless/run_program.h"

namespace farlab::experiment {
namespace {

namespace fs = std::filesystem;

using testing::dynamic_record;
using testing::spreading;
using testing::unseen_of;

class DynamicTable : public ::testing::Test {
 protected:
  void SetUp() override { register_builtin_planners(registry_); }
  PlannerRegistry registry_;
};

TEST_F(DynamicTable, RescuedLostByStartClassAndTheGapToTheOracleSeedBySeed) {
  const std::vector<ResultRecord> records = {
      dynamic_record(1, "qlearning", 2, 2), dynamic_record(2, "qlearning", 4, 0), dynamic_record(3, "qlearning", 3, 1),
      dynamic_record(1, "oracle", 4, 0),    dynamic_record(2, "oracle", 4, 0),
  };
  const Table4 t = make_table4(records, registry_);
  ASSERT_EQ(t.rows.size(), 2u);
  const Table4Row& q = t.rows[0];
  ASSERT_TRUE(q.dynamic);
  EXPECT_EQ(q.dynamic->dynamics.every, 5);
  EXPECT_DOUBLE_EQ(q.dynamic->rescued.mean, 3.0);
  EXPECT_DOUBLE_EQ(q.dynamic->rescued.std, 1.0);
  EXPECT_DOUBLE_EQ(q.dynamic->lost.mean, 1.0);
  EXPECT_DOUBLE_EQ(q.dynamic->pois_by_start[static_cast<int>(Risk::Low)], 3.0);
  EXPECT_DOUBLE_EQ(q.dynamic->rescued_by_start[static_cast<int>(Risk::Low)].mean, 2.0);
  EXPECT_DOUBLE_EQ(q.dynamic->lost_by_start[static_cast<int>(Risk::Low)].mean, 1.0);
  // Seeds 1 and 2 have an oracle: gaps 4 - 2 and 4 - 4; seed 3 has none.
  ASSERT_TRUE(q.dynamic->oracle_gap);
  EXPECT_DOUBLE_EQ(q.dynamic->oracle_gap->mean, 1.0);
  EXPECT_DOUBLE_EQ(q.dynamic->oracle_gap->std, std::sqrt(2.0));
  EXPECT_FALSE(t.rows[1].dynamic->oracle_gap);

  const std::string md = dynamic_markdown(t);
  EXPECT_NE(md.find("every 5 steps with p_burn 0.3, the wind blowing to SE at 5 m/s"), std::string::npos) << md;
  EXPECT_NE(md.find("| qlearning | tuned | 3 | 3.00 ± 1.00 | 1.00 ± 1.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2.0 / 1.0 of 3.0 | 1.00 ± 1.41 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| oracle (clairvoyant ceiling) | best | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| clairvoyant ceiling |\n"), std::string::npos) << md;
  EXPECT_EQ(md.find("On fires never seen"), std::string::npos) << "no unseen flights, no leading table";
}

TEST_F(DynamicTable, UnseenFlightsArePooledOverEveryFlightOfEverySeedBesideTheCeiling) {
  std::vector<ResultRecord> records = {dynamic_record(1, "qlearning", 4, 0), dynamic_record(2, "qlearning", 4, 0)};
  // Seed 1: two flights with CR 1 and 1; seed 2: two with 0.5 and 0.5. All four: mean 0.75, std sqrt(1/12).
  records[0].unseen = unseen_of(2, {1.0, 0.0}, {0, 0}, 2, {4, 4});
  records[1].unseen = unseen_of(2, {0.5, 0.0}, {2, 0}, 1, {2, 2});
  // The ceiling rescued 4 and 4 on seed 1's realisations, 4 and 2 on seed 2's: 14 against the policy's 12.
  records[0].ceiling = Ceiling{unseen_of(2, {1.0, 0.0}, {0, 0}, 2, {4, 4}), true};
  records[1].ceiling = Ceiling{unseen_of(2, {0.75, 0.35355339059327379}, {1, 1}, 2, {4, 2}), false};
  const Table4 t = make_table4(records, registry_);
  const UnseenColumns& u = *t.rows[0].dynamic->unseen;
  EXPECT_EQ(u.flights, 4);
  EXPECT_EQ(u.returned, 3);
  EXPECT_DOUBLE_EQ(u.coverage.mean, 0.75);
  EXPECT_DOUBLE_EQ(u.coverage.std, std::sqrt(1.0 / 12.0));
  EXPECT_DOUBLE_EQ(u.rescued.mean, 3.0);
  EXPECT_DOUBLE_EQ(u.lost.mean, 1.0);
  ASSERT_TRUE(u.ceiling_share && u.foresight);
  EXPECT_DOUBLE_EQ(*u.ceiling_share, 12.0 / 14.0);
  EXPECT_DOUBLE_EQ(u.foresight->mean, 0.5);  // 0, 0, 2, 0
  EXPECT_DOUBLE_EQ(u.foresight->std, 1.0);
  ASSERT_EQ(t.ceilings.size(), 1u);
  const CeilingColumns& c = t.ceilings[0];
  EXPECT_EQ(c.seeds, 2);
  EXPECT_EQ(c.exact, 1);
  EXPECT_EQ(c.flights.flights, 4);
  EXPECT_DOUBLE_EQ(c.flights.rescued.mean, 3.5);
  const std::string md = dynamic_markdown(t);
  EXPECT_NE(
      md.find("| qlearning | tuned | 4 | 3.00 ± 1.15 | 1.00 ± 1.15 | 75 % | 86 % | 0.50 ± 1.00 | 0.750 ± 0.289 |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| clairvoyant ceiling | oracle (best) | 4 | 3.50 ± 1.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| exact 1 of 2 seeds |"), std::string::npos) << md;
  // The unseen fires lead; the own fire follows.
  EXPECT_LT(md.find("## On fires never seen"), md.find("## On the fire it trained on")) << md;
}

TEST_F(DynamicTable, FreshFireRowsStandApartAndStaticTablesHaveNoDynamicReport) {
  std::vector<ResultRecord> records = {dynamic_record(1, "qlearning", 4, 0), dynamic_record(1, "qlearning", 2, 2)};
  records[1].id.fresh_fire = true;
  const Table4 t = make_table4(records, registry_);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1].preset_label(), "tuned, fresh fires");
  EXPECT_TRUE(several_presets(t, "qlearning"));

  ResultRecord fixed;
  fixed.id = {"forest8", {4, 2, 0}, "", 1, "qlearning", "tuned"};
  EXPECT_EQ(dynamic_markdown(make_table4(std::vector<ResultRecord>{fixed}, registry_)), "");
}

// The ceiling is the oracle's default preset; its other presets (a crew that replans) are measured against it.
TEST_F(DynamicTable, TheOraclesOtherPresetsHaveAGapToTheCeiling) {
  std::vector<ResultRecord> records = {dynamic_record(1, "oracle", 4, 0), dynamic_record(1, "oracle", 3, 1)};
  records[1].id.planner_preset = "replan";
  const Table4 t = make_table4(records, registry_);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_TRUE(t.rows[0].dynamic->ceiling);
  EXPECT_FALSE(t.rows[0].dynamic->oracle_gap);
  ASSERT_EQ(t.rows[1].planner_preset, "replan");
  EXPECT_FALSE(t.rows[1].dynamic->ceiling);
  ASSERT_TRUE(t.rows[1].dynamic->oracle_gap);
  EXPECT_DOUBLE_EQ(t.rows[1].dynamic->oracle_gap->mean, 1.0);
  const std::string md = dynamic_markdown(t);
  EXPECT_NE(md.find("| best | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1.00 ± 0.00 |\n"), std::string::npos) << md;
}

TEST(DynamicRecord, ALineKeepsTheFireTheClassesAndTheUnseenFlights) {
  ResultRecord r = dynamic_record(7, "qlearning", 3, 1);
  r.id.fresh_fire = true;
  r.unseen = unseen_of(2, {0.5, 0.1}, {1.5, 0.5}, 1, {1, 3});
  r.ceiling = Ceiling{unseen_of(2, {0.75, 0.0}, {1.0, 0.0}, 2, {3, 3}), true};
  const std::string line = result_line(r);
  const ResultRecord back = record_from_json(nlohmann::json::parse(line), "results.jsonl");
  EXPECT_EQ(back.dynamics, r.dynamics);
  EXPECT_EQ(back.start_risk, r.start_risk);
  EXPECT_EQ(back.metrics.lost, 1);
  EXPECT_EQ(back.metrics.visited, r.metrics.visited);
  EXPECT_TRUE(back.id.fresh_fire);
  ASSERT_TRUE(back.unseen);
  EXPECT_EQ(back.unseen->count, 2);
  EXPECT_EQ(back.unseen->lost.mean, 1.5);
  EXPECT_EQ(back.unseen->returned, 1);
  EXPECT_EQ(back.unseen->rescued, (std::vector<int>{1, 3}));
  ASSERT_TRUE(back.ceiling);
  EXPECT_TRUE(back.ceiling->exact);
  EXPECT_EQ(back.ceiling->flights.rescued, (std::vector<int>{3, 3}));
  EXPECT_EQ(unseen_count(back), 2);
  EXPECT_EQ(result_line(back), line);
  EXPECT_TRUE(back.summary.empty()) << back.summary.dump();
}

TEST(DynamicJob, TheFieldTakesTheExperimentsFireWithTheJobsSeedAndTravelsWhole) {
  JobSpec job;
  job.id = {"forest8", {4, 2, 0}, "", 9, "qlearning", "tuned", true};
  job.dynamics = spreading();
  job.dynamics->seed = 1234;  // replaced by the job's seed
  job.unseen = 3;
  const Scenario s = job_scenario(job);
  ASSERT_TRUE(s.dynamics);
  EXPECT_EQ(s.dynamics->seed, 9u);
  EXPECT_EQ(s.dynamics->p_burn, 0.3);
  const JobSpec back = job_from_json(nlohmann::json::parse(job_to_json(job).dump()));
  EXPECT_EQ(back.id, job.id);
  EXPECT_EQ(back.dynamics, job.dynamics);
  EXPECT_EQ(back.unseen, 3);
  EXPECT_EQ(job_scenario(back), s);
}

TEST(DynamicPlan, FreshFiresDoubleOnlyThePlannersThatCanTrainOnThem) {
  ExperimentPlan plan;
  plan.presets = {find_preset("forest8")};
  plan.pois = {4};
  plan.planners = {{"qlearning", "tuned", true}, {"oracle", "best", false}};
  plan.first_seed = plan.last_seed = 1;
  plan.dynamics = spreading();
  plan.on_fresh_fires = true;
  const std::vector<JobSpec> both = plan_jobs(plan);
  ASSERT_EQ(both.size(), 3u);
  EXPECT_FALSE(both[0].id.fresh_fire);
  EXPECT_TRUE(both[1].id.fresh_fire);
  EXPECT_EQ(both[2].id.planner, "oracle");
  plan.on_one_fire = false;
  const std::vector<JobSpec> fresh = plan_jobs(plan);
  ASSERT_EQ(fresh.size(), 2u);
  EXPECT_TRUE(fresh[0].id.fresh_fire);
  EXPECT_FALSE(fresh[1].id.fresh_fire);  // the oracle plans for the field's own fire
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(DynamicExperiment, TinyGridOnSpreadingFireWritesTheDynamicReport) {
  const fs::path dir = fs::temp_directory_path() / ("farlab-dynamic-experiment-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string grid =
      "experiment --presets forest8 --pois 4 --planners qlearning,oracle --budget qlearning=2000 --seeds 2 "
      "--every 5 --p-burn 0.3 --wind-to SE --wind-speed 5 --jobs 2 --out " +
      (dir / "out").string();
  const auto r = testing::run_headless(grid, (dir / "stderr").string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(read_text(dir / "out" / "results.jsonl"));
  int count = 0;
  std::map<std::uint64_t, nlohmann::json> ceilings;  // by seed: every line of a seed holds the same
  for (std::string line; std::getline(lines, line); ++count) {
    const nlohmann::json j = nlohmann::json::parse(line);
    EXPECT_EQ(j["dynamics"]["seed"], j["seed"]) << line;
    EXPECT_EQ(j["dynamics"]["wind_to"], "SE") << line;
    int pois = 0, rescued = 0, lost = 0;
    for (const char* k : {"HR", "MR", "LR"}) {
      pois += j["start_risk"][k]["pois"].get<int>();
      rescued += j["start_risk"][k]["rescued"].get<int>();
      lost += j["start_risk"][k]["lost"].get<int>();
    }
    EXPECT_EQ(pois, 4) << line;
    EXPECT_DOUBLE_EQ(rescued / 4.0, j["coverage"].get<double>()) << line;
    EXPECT_EQ(lost, j["lost"].get<int>()) << line;
    // Without --unseen a dynamic experiment flies kDefaultUnseen; the ceiling's own preset flies only the ceiling.
    if (j["planner"] == "oracle")
      EXPECT_FALSE(j.contains("unseen")) << line;
    else
      EXPECT_EQ(j["unseen"]["count"], kDefaultUnseen) << line;
    EXPECT_EQ(j["ceiling"]["count"], kDefaultUnseen) << line;
    EXPECT_EQ(j["ceiling"]["rescued"].size(), static_cast<std::size_t>(kDefaultUnseen)) << line;
    const auto [seen, first] = ceilings.emplace(j["seed"].get<std::uint64_t>(), j["ceiling"]);
    EXPECT_EQ(seen->second, j["ceiling"]) << line;
  }
  EXPECT_EQ(count, 4);
  const std::string md = read_text(dir / "out" / "dynamic.md");
  EXPECT_NE(md.find("| Forest 8 (8x8) | 4, 2, 0 | qlearning | tuned, fresh fires | 40 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| clairvoyant ceiling | oracle (best) | 40 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Forest 8 (8x8) | 4, 2, 0 | qlearning | tuned, fresh fires | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| oracle (clairvoyant ceiling) | best | 2 |"), std::string::npos) << md;
  EXPECT_NE(read_text(dir / "out" / "table4.md").find("| clairvoyant ceiling; exact 2 of 2 |"), std::string::npos);
  const std::string manifest = read_text(dir / "out" / "manifest.json");
  EXPECT_NE(manifest.find("\"unseen\""), std::string::npos) << manifest;

  // Resuming with another fire would mix two experiments in one table.
  std::string other = grid;
  other.replace(other.find("--p-burn 0.3"), 12, "--p-burn 0.5");
  const auto mixed = testing::run_headless(other + " --resume", (dir / "stderr2").string());
  EXPECT_EQ(mixed.status, 2) << mixed.err;
  EXPECT_NE(mixed.err.find("fire"), std::string::npos) << mixed.err;
  // --unseen 0 flies none, and no ceiling on them.
  const auto none = testing::run_headless(
      "experiment --presets forest8 --pois 4 --planners oracle --seeds 1 --every 5 --unseen 0 --out " +
          (dir / "none").string(),
      (dir / "stderr4").string());
  ASSERT_EQ(none.status, 0) << none.err;
  const std::string line = read_text(dir / "none" / "results.jsonl");
  EXPECT_EQ(line.find("\"unseen\""), std::string::npos) << line;
  EXPECT_EQ(line.find("\"ceiling\""), std::string::npos) << line;
  EXPECT_EQ(read_text(dir / "none" / "dynamic.md").find("On fires never seen"), std::string::npos);
  // Fresh fires and unseen flights need a fire that spreads.
  for (const char* args : {" --fires fresh", " --unseen 3", " --fires sometimes --dynamic"}) {
    const auto bad = testing::run_headless(
        std::string("experiment --presets forest8 --pois 4 --planners oracle --out ") + (dir / "bad").string() + args,
        (dir / "stderr3").string());
    EXPECT_EQ(bad.status, 2) << args << ": " << bad.err;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace farlab::experiment
