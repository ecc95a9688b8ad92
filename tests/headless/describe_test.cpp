#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <string>

#include "tests/headless/run_program.h"
#include "tests/planners/builtin_values.h"

namespace farlab {
namespace {

namespace fs = std::filesystem;

// train --describe: the values a run would train with, as JSON, without a scenario or training.
class Describe : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("farlab-describe-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  testing::ProgramResult run(const std::string& args) {
    return testing::run_headless("train " + args, (dir_ / "stderr").string());
  }
  // What --describe should print for these values.
  static nlohmann::json expected(const PlannerValues& values) {
    return {{"planner", values.planner()}, {"preset", values.preset()}, {"values", values.to_json()}};
  }
  // Only stderr, nothing written.
  bool wrote_nothing() const { return std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}) == 1; }

  fs::path dir_;
};

TEST_F(Describe, EveryPlannerAndPresetPrintsItsValues) {
  for (const PlannerInfo& info : testing::builtin_registry().all()) {
    for (const PlannerPreset& preset : info.presets) {
      SCOPED_TRACE(info.name + " " + preset.name);
      const auto r = run("--planner " + info.name + " --preset " + preset.name + " --describe");
      ASSERT_EQ(r.status, 0) << r.err;
      const nlohmann::json printed = nlohmann::json::parse(r.out);
      EXPECT_EQ(printed, expected(info.values(preset.name)));
      EXPECT_EQ(printed["values"].size(), info.parameters->size());
    }
    // No --preset: the default, the first.
    const auto r = run("--planner " + info.name + " --describe");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["preset"], info.presets.front().name);
  }
  EXPECT_TRUE(wrote_nothing());
}

TEST_F(Describe, SetValuesOverrideThePreset) {
  const auto r = run("--planner ddqn --preset paper --set hidden_units=16 --set keep_best=true --describe");
  ASSERT_EQ(r.status, 0) << r.err;
  PlannerValues values = testing::values_of("ddqn", "paper");
  values.set("hidden_units", "16");
  values.set("keep_best", "true");
  const nlohmann::json printed = nlohmann::json::parse(r.out);
  EXPECT_EQ(printed, expected(values));
  EXPECT_EQ(printed["values"]["hidden_units"], 16);
  EXPECT_EQ(printed["values"]["learning_rate"], 0.6);  // the paper preset's
}

TEST_F(Describe, UnknownPresetOrParameterIsOneLineAndExitTwo) {
  const struct {
    std::string args, says;
  } bad[] = {
      {"--planner ga --preset fast --describe", "ga: unknown preset 'fast' (known: tuned, paper)"},
      {"--planner ga --set speed=3 --describe", "unknown parameter 'speed' (this planner has: generations, "},
      {"--planner ga --set population=1 --describe", "population: 1 is outside 2..1000000"},
      {"--planner nope --describe", "unknown planner 'nope'"},
      // Without --describe too, before any scenario is read or anything written.
      {"--planner qlearning --preset fast --scenario missing.json --out " + (dir_ / "run").string(),
       "qlearning: unknown preset 'fast'"},
  };
  for (const auto& b : bad) {
    SCOPED_TRACE(b.args);
    const auto r = run(b.args);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find(b.says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_TRUE(wrote_nothing());
}

}  // namespace
}  // namespace farlab
