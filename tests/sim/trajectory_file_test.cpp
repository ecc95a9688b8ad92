#include "sim/trajectory_file.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include "sim/field.h"
#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/json_writer.h"
#include "tests/sim/temp_dir.h"

namespace farlab {
namespace {

namespace fs = std::filesystem;

using testing::read_text;
using testing::write_text;

// A fresh folder per test, removed afterwards.
class TempDir : public testing::TempDir {
 public:
  TempDir() : testing::TempDir("farlab-trajectory-file") {}
};

// SPEC section 5, verbatim, placeholder included.
constexpr const char* kSpecTrajectory = R"({ "format": "farlab-trajectory/1",
  "scenario": { "...": "the whole scenario object, embedded" },
  "planner": "qlearning",
  "actions": ["E", "S", "W", "N", "L"],
  "cells": [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0], [0, 0]],
  "metrics": { "coverage": 0.0, "safety": 1.0, "energy": 0.9725,
               "steps": 5, "collisions": 0, "returned": true,
               "reward": -0.009375 } }
)";
constexpr std::string_view kPlaceholder = R"({ "...": "the whole scenario object, embedded" })";

// SPEC section 5's scenario example, verbatim: the one the trajectory example ran on.
constexpr std::string_view kSpecScenario = R"({ "format": "farlab-scenario/1",
  "name": "forest8-16-8-4-s3",
  "width": 8, "height": 8,
  "base": [0, 0],
  "fires": [[3, 4], [5, 1]],
  "obstacles": [[2, 2]],
  "pois": [[1, 5], [6, 6]],
  "params": { "d_high": 1.5, "d_mod": 3.0, "G": 4.0,
              "E_base": 0.055, "alpha": 0.011, "beta": 0.055, "CE": 10.0,
              "nlr_floor": 0, "terminate_on_collision": false,
              "max_steps": null } })";

std::string spec_trajectory_text() {
  std::string text = kSpecTrajectory;
  text.replace(text.find(kPlaceholder), kPlaceholder.size(), kSpecScenario);
  return text;
}

Trajectory round_trip_through_file(const Trajectory& t) {
  TempDir dir;
  const fs::path file = dir.path() / "trajectory.json";
  write_trajectory_file(file, t);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"trajectory.json"});
  return read_trajectory_file(file);
}

std::vector<Action> letters(std::string_view text) {
  std::vector<Action> out;
  for (char c : text) out.push_back(*action_from_letter(std::string_view(&c, 1)));
  return out;
}

// PoIs of all three risk classes, collisions with fire and an obstacle, then a landing.
Trajectory detailed_trajectory() {
  Scenario s;
  s.name = "every event";
  s.fires = {{3, 0}};
  s.obstacles = {{0, 1}};
  s.pois = {{1, 0}, {2, 0}, {0, 3}};  // MR, HR, LR
  s.params.nlr_floor = 0;
  return make_trajectory(Field(s), "qlearning", replay(Field(s), letters("EEESWWSWSNNENNWL")));
}

TEST(TrajectoryFile, ReadsSpecExample) {
  TempDir dir;
  const fs::path file = dir.path() / "spec.json";
  write_text(file, spec_trajectory_text());
  const Trajectory t = read_trajectory_file(file);
  EXPECT_EQ(t.scenario.name, "forest8-16-8-4-s3");
  EXPECT_EQ(t.scenario.width, 8);
  EXPECT_EQ(t.scenario.pois, (std::vector<Cell>{{1, 5}, {6, 6}}));
  EXPECT_EQ(t.planner, "qlearning");
  EXPECT_EQ(t.actions, letters("ESWNL"));
  EXPECT_EQ(t.cells, (std::vector<Cell>{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {0, 0}}));
  EXPECT_EQ(t.metrics.coverage, 0.0);
  EXPECT_EQ(t.metrics.safety, 1.0);
  EXPECT_EQ(t.metrics.energy, 0.9725);
  EXPECT_EQ(t.metrics.steps, 5);
  EXPECT_EQ(t.metrics.collisions, 0);
  EXPECT_TRUE(t.metrics.returned);
  EXPECT_EQ(t.metrics.reward, -0.009375);
  EXPECT_FALSE(t.detailed_metrics);
  // SPEC: replaying the actions on the scenario gives exactly the cells and metrics.
  EXPECT_EQ(trajectory_disagreements(t, replay(Field(t.scenario), t.actions)), std::vector<std::string>{});
  EXPECT_EQ(dir.names(), std::vector<std::string>{"spec.json"});
}

// SPEC section 7's vectors-a field and flight: the fire reaches all three PoIs.
Trajectory dynamic_trajectory() {
  Scenario s;
  s.name = "vectors-a";
  s.width = 6;
  s.height = 5;
  s.fires = {{2, 2}};
  s.obstacles = {{3, 1}};
  s.pois = {{4, 2}, {1, 3}, {5, 4}};
  s.dynamics = Dynamics{1, 0.35, Wind::E, 6.0, 42, false};
  return make_trajectory(Field(s), "hand", replay(Field(s), letters("EWEWEWEW")));
}

TEST(TrajectoryFile, DynamicTrajectoryIsV2WithLostAndRoundTrips) {
  const Trajectory t = dynamic_trajectory();
  EXPECT_EQ(t.metrics.lost, 3);
  const nlohmann::ordered_json j = trajectory_to_json(t);
  EXPECT_EQ(j["format"], "farlab-trajectory/2");
  EXPECT_EQ(j["scenario"]["format"], "farlab-scenario/2");
  EXPECT_EQ(j["metrics"]["lost"], 3);
  EXPECT_EQ(j["metrics"]["visited"].dump(), R"({"HR":0,"MR":0,"LR":0})");
  EXPECT_EQ(round_trip_through_file(t), t);
  EXPECT_EQ(trajectory_disagreements(t, replay(Field(t.scenario), t.actions)), std::vector<std::string>{});
  // A static one stays /1 without the new metrics.
  const nlohmann::ordered_json plain = trajectory_to_json(detailed_trajectory());
  EXPECT_EQ(plain["format"], "farlab-trajectory/1");
  EXPECT_FALSE(plain["metrics"].contains("lost"));
}

TEST(TrajectoryFile, V2NeedsDynamicsAndLost) {
  nlohmann::json j = nlohmann::json::parse(trajectory_to_json(dynamic_trajectory()).dump());
  nlohmann::json v1 = j;
  v1["format"] = "farlab-trajectory/1";
  try {
    trajectory_from_json(v1, "t.json");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        R"(t.json: format: is "farlab-trajectory/1", but its scenario has dynamics or no-fly cells (write "farlab-trajectory/2"))");
  }
  j["metrics"].erase("lost");
  try {
    trajectory_from_json(j, "t.json");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()), "t.json: metrics.lost: is missing");
  }
}

TEST(TrajectoryFile, TamperedDynamicTrajectoryDisagrees) {
  Trajectory t = dynamic_trajectory();
  t.metrics.lost = 2;
  const auto lines = trajectory_disagreements(t, replay(Field(t.scenario), t.actions));
  EXPECT_EQ(lines, std::vector<std::string>{"metrics.lost: file has 2, replay gives 3"});
  t = dynamic_trajectory();
  t.scenario.dynamics->seed = 43;  // another fire: other collisions, other losses
  EXPECT_FALSE(trajectory_disagreements(t, replay(Field(t.scenario), t.actions)).empty());
}

TEST(TrajectoryFile, WritesCoreMetricsOnlyWhenNotDetailed) {
  const Trajectory t = trajectory_from_json(parse_json_text(spec_trajectory_text(), "spec"), "spec");
  EXPECT_EQ(round_trip_through_file(t), t);
  const std::string text = to_file_text(trajectory_to_json(t));
  TempDir dir;
  write_trajectory_file(dir.path() / "t.json", t);
  EXPECT_EQ(read_text(dir.path() / "t.json"), text);
  EXPECT_EQ(text.find("reward_parts"), std::string::npos);
  EXPECT_EQ(text.find("rescue_step"), std::string::npos);
  EXPECT_NE(
      text.find("  \"actions\": [\"E\", \"S\", \"W\", \"N\", \"L\"],\n  \"cells\": [\n    [0, 0],\n    [1, 0],\n"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("\"scenario\": {\n    \"format\": \"farlab-scenario/1\",\n"), std::string::npos) << text;
}

TEST(TrajectoryFile, RoundTripsDetailedMetrics) {
  const Trajectory t = detailed_trajectory();
  ASSERT_TRUE(t.detailed_metrics);
  ASSERT_EQ(t.metrics.collisions, 3);
  ASSERT_TRUE(t.metrics.returned);
  for (const auto& step : t.metrics.rescue_step) ASSERT_TRUE(step.has_value());
  ASSERT_NE(t.metrics.reward_parts.col, 0);
  EXPECT_EQ(round_trip_through_file(t), t);
  EXPECT_EQ(trajectory_from_json(trajectory_to_json(t), "memory"), t);
  const std::string text = to_file_text(trajectory_to_json(t));
  EXPECT_NE(text.find("\"reward_parts\": {\n      \"end\": 6.0,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"rescue_step\": {\n      \"HR\": 2.0,\n      \"MR\": 1.0,\n      \"LR\": 9.0\n"),
            std::string::npos)
      << text;
}

TEST(TrajectoryFile, RoundTripsUnsetRescueSteps) {
  Trajectory t = detailed_trajectory();
  t = make_trajectory(Field(t.scenario), "oracle", replay(Field(t.scenario), letters("SL")));
  ASSERT_FALSE(t.metrics.rescue_step[0].has_value());
  EXPECT_EQ(round_trip_through_file(t), t);
}

TEST(TrajectoryFile, RoundTripsOddField) {
  Scenario s;
  s.width = 7;
  s.height = 3;
  s.base = {3, 1};
  s.fires = {{0, 0}};
  s.obstacles = {{6, 2}};
  s.pois = {{6, 0}, {1, 2}};
  s.params.max_steps = 9;
  const Trajectory t = make_trajectory(Field(s), "ga", replay(Field(s), letters("EEENSSWWWWWLNL")));
  ASSERT_EQ(t.actions.size(), 9u);  // the step cap ended it
  EXPECT_EQ(round_trip_through_file(t), t);
}

TEST(TrajectoryFile, RoundTripsLongEpisodeOnLargestField) {
  Scenario s;
  s.width = s.height = kMaxFieldSide;
  s.fires = {{10, 5}, {40, 30}};
  s.obstacles = {{20, 20}};
  s.pois = {{63, 0}, {0, 63}, {32, 32}, {11, 5}};
  s.params.CE = 1000;
  std::string snake;
  for (int row = 0; row < kMaxFieldSide; ++row) {
    snake.append(kMaxFieldSide - 1, row % 2 == 0 ? 'E' : 'W');
    if (row + 1 < kMaxFieldSide) snake += 'S';
  }
  const Trajectory t = make_trajectory(Field(s), "a2c", replay(Field(s), letters(snake)));
  ASSERT_EQ(t.actions.size(), snake.size());
  EXPECT_EQ(round_trip_through_file(t), t);
}

TEST(TrajectoryFile, RefusesToWriteWhatItCouldNotRead) {
  TempDir dir;
  Trajectory t = detailed_trajectory();
  t.cells.pop_back();
  try {
    write_trajectory_file(dir.path() / "t.json", t);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "cannot write trajectory: cells: has 16 entries, expected 17 (one more than the 16 actions)");
  }
  t = detailed_trajectory();
  t.metrics.energy = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(write_trajectory_file(dir.path() / "t.json", t), std::invalid_argument);
  EXPECT_TRUE(dir.names().empty());
}

// Malformed input: one line per case.
enum class Text { Patch, Whole };  // a JSON merge patch (RFC 7386) applied to SPEC's example, or the whole file
enum class Match { Exact, Prefix };
struct BadInput {
  const char* name;
  const char* text;
  const char* expected;  // the message after "FILE: "
  Text kind = Text::Patch;
  Match match = Match::Exact;
};

std::string file_text(const BadInput& c) {
  if (c.kind == Text::Whole) return c.text;
  nlohmann::json doc = nlohmann::json::parse(spec_trajectory_text());
  doc.merge_patch(nlohmann::json::parse(c.text));
  return doc.dump(2);
}

// Kept unwrapped so each case stays one line.
// clang-format off
const BadInput kBadTrajectories[] = {
    {"WrongFormat", R"({"format": "farlab-scenario/1"})", R"(format: expected "farlab-trajectory/1" or "farlab-trajectory/2" or "farlab-trajectory/3", got "farlab-scenario/1")"},
    {"MissingFormat", R"({"format": null})", R"(format: is missing (expected "farlab-trajectory/1" or "farlab-trajectory/2" or "farlab-trajectory/3"))"},
    {"UnknownField", R"({"seed": 3})", "seed: unknown field"},
    {"MissingScenario", R"({"scenario": null})", "scenario: is missing"},
    {"ScenarioNotObject", R"({"scenario": "forest8"})", "scenario: must be an object, got string"},
    {"SpecPlaceholderScenario", kSpecTrajectory, R"(scenario.format: is missing (expected "farlab-scenario/1" or "farlab-scenario/2" or "farlab-scenario/3"))", Text::Whole},
    {"ScenarioWrongFormat", R"({"scenario": {"format": "farlab-scenario/4"}})", R"(scenario.format: expected "farlab-scenario/1" or "farlab-scenario/2" or "farlab-scenario/3", got "farlab-scenario/4")"},
    {"FleetInAV1Trajectory", R"({"scenario": {"format": "farlab-scenario/3", "fleet": {"size": 2}}})", R"(format: is "farlab-trajectory/1", but its scenario has a fleet of 2 UAVs (write "farlab-trajectory/3"))"},
    {"ScenarioWidthString", R"({"scenario": {"width": "8"}})", "scenario.width: must be an integer, got string"},
    {"ScenarioFireOutside", R"({"scenario": {"fires": [[3, 4], [5, 1], [9, 1]]}})", "scenario.fires[2]: cell (9, 1) is outside the 8x8 field"},
    {"ScenarioPoiOnFire", R"({"scenario": {"pois": [[5, 1]]}})", "scenario.pois[0]: cell (5, 1) is already used by fires[1]"},
    {"ScenarioCEZero", R"({"scenario": {"params": {"CE": 0}}})", "scenario.params.CE: must be greater than 0"},
    {"ScenarioUnknownParam", R"({"scenario": {"params": {"E_bsae": 1}}})", "scenario.params.E_bsae: unknown parameter"},
    {"MissingPlanner", R"({"planner": null})", "planner: is missing"},
    {"PlannerNumber", R"({"planner": 7})", "planner: must be a string, got 7"},
    {"UnknownAction", R"({"actions": ["E", "S", "W", "X", "L"]})", R"(actions[3]: unknown action "X" (expected N, E, S, W or L))"},
    {"LowercaseAction", R"({"actions": ["e", "S", "W", "N", "L"]})", R"(actions[0]: unknown action "e" (expected N, E, S, W or L))"},
    {"TwoLetterAction", R"({"actions": ["E", "S", "W", "N", "LL"]})", R"(actions[4]: unknown action "LL" (expected N, E, S, W or L))"},
    {"ActionNotString", R"({"actions": ["E", 2, "W", "N", "L"]})", "actions[1]: must be a string, got 2"},
    {"ActionsNotArray", R"({"actions": "ESWNL"})", "actions: must be an array, got string"},
    {"MissingCells", R"({"cells": null})", "cells: is missing"},
    {"TooFewCells", R"({"cells": [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]})", "cells: has 5 entries, expected 6 (one more than the 5 actions)"},
    {"TooManyCells", R"({"cells": [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0], [0, 0], [0, 0]]})", "cells: has 7 entries, expected 6 (one more than the 5 actions)"},
    {"CellOutside", R"({"cells": [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0], [8, 0]]})", "cells[5]: cell (8, 0) is outside the 8x8 field"},
    {"CellNotPair", R"({"cells": [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0], 0]})", "cells[5]: must be a cell [x, y], got 0"},
    {"CellFraction", R"({"cells": [[0, 0], [1, 0.5], [1, 1], [0, 1], [0, 0], [0, 0]]})", "cells[1][1]: must be an integer, got 0.5"},
    {"MissingMetrics", R"({"metrics": null})", "metrics: is missing"},
    {"MetricsNotObject", R"({"metrics": []})", "metrics: must be an object, got array"},
    {"MetricsStepsString", R"({"metrics": {"steps": "5"}})", "metrics.steps: must be an integer, got string"},
    {"MetricsStepsFloat", R"({"metrics": {"steps": 5.0}})", "metrics.steps: must be an integer, got 5.0"},
    {"MetricsEnergyString", R"({"metrics": {"energy": "high"}})", "metrics.energy: must be a number, got string"},
    {"MetricsReturnedNumber", R"({"metrics": {"returned": 1}})", "metrics.returned: must be true or false, got 1"},
    {"MetricsMissingCoverage", R"({"metrics": {"coverage": null}})", "metrics.coverage: is missing"},
    {"MetricsMissingReward", R"({"metrics": {"reward": null}})", "metrics.reward: is missing"},
    {"MetricsNegativeCollisions", R"({"metrics": {"collisions": -1}})", "metrics.collisions: must not be negative"},
    {"UnknownMetric", R"({"metrics": {"score": 1}})", "metrics.score: unknown metric"},
    {"OnlyRewardParts", R"({"metrics": {"reward_parts": {"end": 0, "poi": 0, "col": 0, "pow": -0.009375}}})", "metrics.rescue_step: is missing (reward_parts and rescue_step come together)"},
    {"OnlyRescueStep", R"({"metrics": {"rescue_step": {"HR": 1, "MR": 2, "LR": 3}}})", "metrics.reward_parts: is missing (reward_parts and rescue_step come together)"},
    {"RewardPartMissing", R"({"metrics": {"reward_parts": {"end": 0, "poi": 0, "col": 0}, "rescue_step": {"HR": 1, "MR": 2, "LR": 3}}})", "metrics.reward_parts.pow: is missing"},
    {"RescueStepMissingClass", R"({"metrics": {"reward_parts": {"end": 0, "poi": 0, "col": 0, "pow": 0}, "rescue_step": {"HR": 1, "MR": 2}}})", "metrics.rescue_step.LR: is missing"},
    {"RescueStepString", R"({"metrics": {"reward_parts": {"end": 0, "poi": 0, "col": 0, "pow": 0}, "rescue_step": {"HR": "3", "MR": 2, "LR": 3}}})", "metrics.rescue_step.HR: must be a number or null, got string"},
    {"UnknownRiskClass", R"({"metrics": {"reward_parts": {"end": 0, "poi": 0, "col": 0, "pow": 0}, "rescue_step": {"XR": 1}}})", "metrics.rescue_step.XR: unknown risk class"},
    {"OverflowInMetrics", R"({"format": "farlab-trajectory/1", "metrics": {"energy": 1e400}})", "metrics.energy: number 1e400 is out of range", Text::Whole},
    {"Truncated", R"({ "format": "farlab-trajectory/1", "planner": "qlearning", "actions": ["E", "S)", "not valid JSON: line 1, column 79: syntax error while parsing value - invalid string: missing closing quote; " "last read: '\"S'", Text::Whole, Match::Prefix},
    {"Empty", "", "file is empty", Text::Whole},
    {"NotObject", "[]", "must be an object, got array", Text::Whole},
};
// clang-format on

class TrajectoryRejection : public ::testing::TestWithParam<BadInput> {};

TEST_P(TrajectoryRejection, NamesFileFieldAndProblem) {
  const BadInput& c = GetParam();
  TempDir dir;
  const fs::path file = dir.path() / "bad.json";
  write_text(file, file_text(c));
  try {
    read_trajectory_file(file);
    FAIL() << "accepted:\n" << file_text(c);
  } catch (const FileError& e) {
    const std::string message = e.what();
    const std::string expected = file.string() + ": " + c.expected;
    if (c.match == Match::Exact)
      EXPECT_EQ(message, expected);
    else
      EXPECT_TRUE(message.starts_with(expected)) << message;
    EXPECT_EQ(e.file, file.string());
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
  EXPECT_EQ(dir.names(), std::vector<std::string>{"bad.json"});
}

INSTANTIATE_TEST_SUITE_P(Malformed, TrajectoryRejection, ::testing::ValuesIn(kBadTrajectories),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace farlab
