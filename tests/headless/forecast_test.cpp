#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "sim/episode_record.h"
#include "sim/generation.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"
#include "tests/headless/run_program.h"
#include "tests/sim/temp_dir.h"

namespace farlab {
namespace {

Scenario spreading_forest8() {
  Scenario s = generate_preset_scenario(*find_preset("forest8"), {16, 8, 4}, 3);
  s.dynamics = Dynamics{.every = 2, .p_burn = 0.3, .seed = 5};
  return s;
}

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(ForecastCommand, WritesAForecastFromAScenario) {
  testing::TempDir dir("farlab-forecast-command");
  const Scenario s = spreading_forest8();
  write_scenario_file(dir.path() / "f.json", s);
  const auto r =
      testing::run_headless("forecast --scenario " + (dir.path() / "f.json").string() +
                                " --members 200 --ticks 5 --seed 4 -o " + (dir.path() / "forecast.json").string(),
                            (dir.path() / "stderr").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(dir.path() / "forecast.json");
  EXPECT_EQ(j["format"], "farlab-forecast/1");
  EXPECT_EQ(scenario_from_json(j["scenario"], "forecast.json"), s);
  EXPECT_EQ(j["members"], 200);
  EXPECT_EQ(j["forecast_seed"], 4);
  EXPECT_EQ(j["ticks"], nlohmann::json::array({1, 2, 3, 4, 5}));
  EXPECT_EQ(j["p_burning"].size(), 5u);
  EXPECT_EQ(j["pois"].size(), 16u);
}

TEST(ForecastCommand, FromAStepOfATrajectory) {
  testing::TempDir dir("farlab-forecast-command");
  const Scenario s = spreading_forest8();
  const Field field(s);
  const std::vector<Action> actions(9, Action::East);
  write_trajectory_file(dir.path() / "t.json", make_trajectory(field, "test", replay(field, actions)));
  const auto r = testing::run_headless("forecast --trajectory " + (dir.path() / "t.json").string() + " --step 5 -o " +
                                           (dir.path() / "forecast.json").string(),
                                       (dir.path() / "stderr").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(dir.path() / "forecast.json");
  EXPECT_EQ(j["from_step"], 5);
  EXPECT_EQ(j["from_tick"], 2);
  EXPECT_EQ(j["members"], 1000);
  EXPECT_EQ(j["forecast_seed"], 0);
  EXPECT_EQ(j["ticks"].size(), 30u);
  EXPECT_EQ(j["ticks"][0], 3);
}

TEST(ForecastCommand, BadInputExitsTwoWithOneLineAndWritesNothing) {
  testing::TempDir dir("farlab-forecast-command");
  Scenario still = spreading_forest8();
  still.dynamics.reset();
  write_scenario_file(dir.path() / "static.json", still);
  write_scenario_file(dir.path() / "f.json", spreading_forest8());
  const std::string f = (dir.path() / "f.json").string();
  for (const std::string& args :
       {"--scenario " + (dir.path() / "static.json").string(), "--scenario " + f + " --step 2",
        "--scenario " + f + " --members 0", "--scenario " + f + " --ticks x", std::string()}) {
    const auto r = testing::run_headless("forecast " + args + " -o " + (dir.path() / "forecast.json").string(),
                                         (dir.path() / "stderr").string());
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "forecast.json")) << args;
  }
  const auto r = testing::run_headless(
      "forecast --scenario " + (dir.path() / "static.json").string() + " -o " + (dir.path() / "forecast.json").string(),
      (dir.path() / "stderr").string());
  EXPECT_NE(r.err.find("forecast needs a spreading fire"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace farlab
