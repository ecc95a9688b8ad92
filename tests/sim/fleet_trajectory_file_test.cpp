// farlab-trajectory/3 (SPEC section 10): a fleet's flight written as one letter per UAV and
// joint step, "-" for the UAVs done flying, K cells per entry and the fleet's metrics; read back
// and replayed to the same; every malformed file refused naming the joint step and the UAV.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "sim/field.h"
#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/json_writer.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"
#include "tests/sim/ascii_field.h"
#include "tests/sim/temp_dir.h"

namespace farlab {
namespace {

namespace fs = std::filesystem;

using testing::ascii_field;
using testing::read_text;
using testing::write_text;
constexpr Action N = Action::North, E = Action::East, S = Action::South, W = Action::West, L = Action::Land;

class TempDir : public testing::TempDir {
 public:
  TempDir() : testing::TempDir("farlab-fleet-trajectory-file") {}
};

Scenario with_fleet(Scenario s, int k) {
  s.fleet = k;
  return s;
}

JointAction joint(std::initializer_list<Action> actions) {
  JointAction j{};
  std::copy(actions.begin(), actions.end(), j.begin());
  return j;
}

// Two UAVs take a PoI each; UAV 0 lands after three joint steps, UAV 1 after five. The actions
// given for UAV 0 once landed (N, E) are not read and not written.
const Scenario kTwoUavs = with_fleet(ascii_field({"BP..", "P...", "...."}), 2);
const std::vector<JointAction> kTwoUavFlight = {joint({E, S}), joint({W, N}), joint({L, S}), joint({N, N}),
                                                joint({E, L})};

FleetTrajectory two_uav_trajectory() {
  const Field field(kTwoUavs);
  return make_trajectory(field, "hand", replay_fleet(field, kTwoUavFlight));
}

FleetTrajectory as_fleet(const AnyTrajectory& t) {
  EXPECT_TRUE(std::holds_alternative<FleetTrajectory>(t));
  return std::get<FleetTrajectory>(t);
}

FleetTrajectory round_trip_through_file(const FleetTrajectory& t) {
  TempDir dir;
  const fs::path file = dir.path() / "trajectory.json";
  write_trajectory_file(file, t);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"trajectory.json"});
  return as_fleet(read_any_trajectory_file(file));
}

TEST(FleetTrajectoryFile, WritesALetterPerUavAndADashForTheDone) {
  const FleetTrajectory t = two_uav_trajectory();
  const nlohmann::ordered_json j = trajectory_to_json(t);
  EXPECT_EQ(j["format"], "farlab-trajectory/3");
  EXPECT_EQ(j["scenario"]["format"], "farlab-scenario/3");
  EXPECT_EQ(j["scenario"]["fleet"]["size"], 2);
  EXPECT_EQ(j["actions"].dump(), R"(["ES","WN","LS","-N","-L"])");
  EXPECT_EQ(j["cells"].dump(), "[[[0,0],[0,0]],[[1,0],[0,1]],[[0,0],[0,0]],[[0,0],[0,1]],[[0,0],[0,0]],[[0,0],[0,0]]]");
  const nlohmann::ordered_json& m = j["metrics"];
  EXPECT_EQ(m["coverage"], 1.0);
  EXPECT_EQ(m["steps"], 5);  // the makespan
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["returned"], true);
  EXPECT_EQ(m["landed"], 2);
  EXPECT_EQ(m["rescue_step"]["LR"], 1.0);  // both PoIs in joint step 1
  ASSERT_EQ(m["uavs"].size(), 2u);
  EXPECT_EQ(m["uavs"][0]["steps"], 3);
  EXPECT_EQ(m["uavs"][1]["steps"], 5);
  EXPECT_EQ(m["uavs"][0]["visited"], 1);
  EXPECT_EQ(m["uavs"][1]["visited"], 1);
  EXPECT_EQ(m["uavs"][1]["returned"], true);
  EXPECT_EQ(m["reward"].get<double>(), m["uavs"][0]["reward"].get<double>() + m["uavs"][1]["reward"].get<double>());
  EXPECT_FALSE(m.contains("lost"));  // a static field
  // The joint steps on one line, as a lone UAV's actions.
  EXPECT_NE(to_file_text(j).find(R"("actions": ["ES", "WN", "LS", "-N", "-L"],)"), std::string::npos)
      << to_file_text(j);
}

TEST(FleetTrajectoryFile, RoundTripsAndReplaysToItsCellsAndMetrics) {
  const FleetTrajectory t = two_uav_trajectory();
  EXPECT_EQ(t.actions[4], joint({Action{}, L}));  // the unread entry as the file's "-" reads
  const FleetTrajectory back = round_trip_through_file(t);
  EXPECT_EQ(back, t);
  const FleetRecord replayed = replay_trajectory(Field(back.scenario), back);
  EXPECT_EQ(replayed.metrics.uavs, back.metrics.uavs);
  EXPECT_EQ(trajectory_disagreements(back, replayed), std::vector<std::string>{});
}

TEST(FleetTrajectoryFile, AUavLostToItsBatteryTakesDashesFromThen) {
  Params p;
  p.CE = 5 * p.E_base;
  p.beta = p.E_base;
  const Field field(with_fleet(ascii_field({"BF..", "....", "...."}, p), 2));
  // UAV 0 into the fire twice, then out of battery on (0, 1) in joint step 3.
  const std::vector<JointAction> flight = {joint({E, S}), joint({E, N}), joint({S, S}), joint({N, N})};
  const FleetTrajectory t = make_trajectory(field, "hand", replay_fleet(field, flight));
  const nlohmann::ordered_json j = trajectory_to_json(t);
  EXPECT_EQ(j["actions"].dump(), R"(["ES","EN","SS","-N"])") << j["metrics"].dump();
  EXPECT_EQ(t.cells[3][0], (Cell{0, 1}));
  EXPECT_EQ(t.cells[4][0], (Cell{0, 1}));  // a UAV done flying keeps its last cell
  EXPECT_EQ(j["metrics"]["landed"], 0);
  EXPECT_EQ(j["metrics"]["returned"], false);
  EXPECT_EQ(round_trip_through_file(t), t);

  nlohmann::json tampered = nlohmann::json::parse(j.dump());
  tampered["actions"][3] = "NN";
  try {
    any_trajectory_from_json(tampered, "t.json");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_STREQ(
        e.what(),
        R"(t.json: actions[3]: joint step 4: UAV 0 is done flying (its battery ran out), but has "N" (expected "-"))");
  }
}

TEST(FleetTrajectoryFile, ADynamicFleetWritesItsLossesAndVisitsPerClass) {
  Scenario s = with_fleet(ascii_field({"B.P.P", ".F..P", "P..O.", "..P.P"}), 3);
  s.dynamics = Dynamics{2, 0.4, Wind::E, 3.0, 5, true};
  const Field field(s);
  std::vector<JointAction> flight;
  for (int k = 0; k < 6; ++k) flight.push_back(joint({E, S, k % 2 ? W : E}));
  flight.push_back(joint({W, N, W}));
  const FleetTrajectory t = make_trajectory(field, "hand", replay_fleet(field, flight));
  const nlohmann::ordered_json j = trajectory_to_json(t);
  EXPECT_EQ(j["format"], "farlab-trajectory/3");
  EXPECT_EQ(j["scenario"]["format"], "farlab-scenario/3");
  EXPECT_TRUE(j["metrics"].contains("lost"));
  EXPECT_TRUE(j["metrics"].contains("visited"));
  EXPECT_EQ(round_trip_through_file(t), t);
  EXPECT_EQ(trajectory_disagreements(t, replay_trajectory(field, t)), std::vector<std::string>{});
  FleetTrajectory other = t;
  other.scenario.dynamics->seed = 6;  // another fire
  EXPECT_FALSE(trajectory_disagreements(other, replay_trajectory(Field(other.scenario), other)).empty());
}

// SPEC: a fleet of one is a lone UAV, and its file is what the program wrote before fleets: this
// text is the trajectory.json `farlab-headless train --planner oracle` wrote at commit 3d09d79.
TEST(FleetTrajectoryFile, AFleetOfOneIsWrittenByteForByteAsBefore) {
  Scenario s;
  s.name = "golden";
  s.width = 3;
  s.height = 2;
  s.fires = {{2, 1}};
  s.pois = {{1, 1}, {2, 0}};
  s.fleet = 1;
  const Field field(s);
  const std::vector<Action> flight = {E, E, W, S, N, W, L};
  const Trajectory t = make_trajectory(field, "oracle", replay(field, flight));
  TempDir dir;
  write_trajectory_file(dir.path() / "t.json", t);
  EXPECT_EQ(read_text(dir.path() / "t.json"), R"({
  "format": "farlab-trajectory/1",
  "scenario": {
    "format": "farlab-scenario/1",
    "name": "golden",
    "width": 3,
    "height": 2,
    "base": [0, 0],
    "fires": [
      [2, 1]
    ],
    "obstacles": [],
    "pois": [
      [1, 1],
      [2, 0]
    ],
    "params": {
      "d_high": 1.5,
      "d_mod": 3.0,
      "G": 4.0,
      "E_base": 0.055,
      "alpha": 0.011,
      "beta": 0.055,
      "CE": 10.0,
      "nlr_floor": 0,
      "terminate_on_collision": false,
      "max_steps": null
    }
  },
  "planner": "oracle",
  "actions": ["E", "E", "W", "S", "N", "W", "L"],
  "cells": [
    [0, 0],
    [1, 0],
    [2, 0],
    [1, 0],
    [1, 1],
    [1, 0],
    [0, 0],
    [0, 0]
  ],
  "metrics": {
    "coverage": 1.0,
    "safety": 1.0,
    "energy": 0.9593,
    "steps": 7,
    "collisions": 0,
    "returned": true,
    "reward": 3.9,
    "reward_parts": {
      "end": 4.0,
      "poi": 0.0,
      "col": 0.0,
      "pow": -0.09999999999999999
    },
    "rescue_step": {
      "HR": 3.0,
      "MR": null,
      "LR": null
    }
  }
}
)");
  EXPECT_TRUE(std::holds_alternative<Trajectory>(read_any_trajectory_file(dir.path() / "t.json")));
}

TEST(FleetTrajectoryFile, TamperedFilesDisagreeWithTheReplayNamingTheUav) {
  const FleetTrajectory t = two_uav_trajectory();
  const FleetRecord replayed = replay_trajectory(Field(t.scenario), t);
  FleetTrajectory energy = t;
  energy.metrics.uavs[1].energy = 0.5;
  EXPECT_EQ(trajectory_disagreements(energy, replayed),
            std::vector<std::string>{
                fmt::format("metrics.uavs[1].energy: file has 0.5, replay gives {}", replayed.metrics.uavs[1].energy)});
  FleetTrajectory cells = t;
  cells.cells[2][1] = {1, 0};
  EXPECT_EQ(trajectory_disagreements(cells, replayed),
            std::vector<std::string>{"cells[2][1]: file has (1, 0), replay gives (0, 0) (UAV 1 after joint step 2)"});
  FleetTrajectory landed = t;
  landed.metrics.landed = 1;
  landed.metrics.fleet.returned = false;
  EXPECT_EQ(trajectory_disagreements(landed, replayed),
            (std::vector<std::string>{"metrics.returned: file has false, replay gives true",
                                      "metrics.landed: file has 1, replay gives 2"}));
  // A joint step after the last landing, every UAV done: well formed, but the episode is over.
  FleetTrajectory longer = t;
  longer.actions.push_back(JointAction{});
  longer.cells.push_back(longer.cells.back());
  const FleetTrajectory read = as_fleet(any_trajectory_from_json(trajectory_to_json(longer), "t.json"));
  EXPECT_EQ(trajectory_to_json(longer)["actions"].back(), "--");
  EXPECT_EQ(trajectory_disagreements(read, replay_trajectory(Field(read.scenario), read)),
            (std::vector<std::string>{"actions[5]: the episode already ended after joint step 5",
                                      "cells: file has 7 entries, replay gives 6"}));
}

TEST(FleetTrajectoryFile, RefusesToWriteWhatItCouldNotRead) {
  TempDir dir;
  FleetTrajectory t = two_uav_trajectory();
  t.cells[3].pop_back();
  try {
    write_trajectory_file(dir.path() / "t.json", t);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "cannot write trajectory: cells[3]: must hold 2 cells, one per UAV, not 1");
  }
  // A fleet of one is a lone UAV's file, a Trajectory's to write.
  const Field one(with_fleet(kTwoUavs, 1));
  const FleetTrajectory lone = make_trajectory(one, "hand", replay_fleet(one, {{joint({L})}}));
  EXPECT_THROW(write_trajectory_file(dir.path() / "t.json", lone), std::invalid_argument);
  t = two_uav_trajectory();
  t.scenario.fleet = 9;
  try {
    write_trajectory_file(dir.path() / "t.json", t);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "cannot write scenario: fleet.size: is 9, outside 1..8");
  }
  EXPECT_TRUE(dir.names().empty());
}

TEST(FleetTrajectoryFile, TheLoneReaderNamesAFleetsFile) {
  try {
    trajectory_from_json(trajectory_to_json(two_uav_trajectory()), "t.json");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_STREQ(
        e.what(),
        R"(t.json: format: is "farlab-trajectory/3", a fleet of 2 UAVs: only a lone UAV's "farlab-trajectory/1" or "farlab-trajectory/2" is read here)");
  }
}

// Malformed input: a JSON merge patch (RFC 7386) on the two UAVs' file, one line per case.
struct BadInput {
  const char* name;
  const char* patch;
  const char* expected;  // the message after "FILE: "
};

// clang-format off
const BadInput kBadFleetTrajectories[] = {
    {"StepOneLetterShort", R"({"actions": ["ES", "W", "LS", "-N", "-L"]})", R"(actions[1]: joint step 2: "W" is not 2 letters (one per UAV, "-" for a UAV done flying))"},
    {"StepOneLetterLong", R"({"actions": ["ESN", "WN", "LS", "-N", "-L"]})", R"(actions[0]: joint step 1: "ESN" is not 2 letters (one per UAV, "-" for a UAV done flying))"},
    {"StepEmpty", R"({"actions": ["ES", "WN", "LS", "", "-L"]})", R"(actions[3]: joint step 4: "" is not 2 letters (one per UAV, "-" for a UAV done flying))"},
    {"DashForAFlyingUav", R"({"actions": ["ES", "W-", "LS", "-N", "-L"]})", R"(actions[1]: joint step 2: UAV 1 is still flying, but has "-")"},
    {"DashForTheFirstUav", R"({"actions": ["-S", "WN", "LS", "-N", "-L"]})", R"(actions[0]: joint step 1: UAV 0 is still flying, but has "-")"},
    {"LetterForALandedUav", R"({"actions": ["ES", "WN", "LS", "NN", "-L"]})", R"(actions[3]: joint step 4: UAV 0 is done flying (it landed), but has "N" (expected "-"))"},
    {"LetterAfterTheEnd", R"({"actions": ["ES", "WN", "LS", "-N", "-L", "-E"], "cells": [[[0,0],[0,0]],[[1,0],[0,1]],[[0,0],[0,0]],[[0,0],[0,1]],[[0,0],[0,0]],[[0,0],[0,0]],[[0,0],[0,0]]]})", R"(actions[5]: joint step 6: UAV 1 is done flying (it landed), but has "E" (expected "-"))"},
    {"UnknownLetter", R"({"actions": ["EX", "WN", "LS", "-N", "-L"]})", R"(actions[0]: joint step 1: UAV 1: unknown action "X" in "EX" (expected N, E, S, W, L or -))"},
    {"LowercaseLetter", R"({"actions": ["eS", "WN", "LS", "-N", "-L"]})", R"(actions[0]: joint step 1: UAV 0: unknown action "e" in "eS" (expected N, E, S, W, L or -))"},
    {"LoneLetters", R"({"actions": ["E", "S", "W", "N", "L"]})", R"(actions[0]: joint step 1: "E" is not 2 letters (one per UAV, "-" for a UAV done flying))"},
    {"StepNotString", R"({"actions": ["ES", ["W", "N"], "LS", "-N", "-L"]})", "actions[1]: must be a string, got array"},
    {"TooFewCells", R"({"cells": [[[0,0],[0,0]],[[1,0],[0,1]],[[0,0],[0,0]],[[0,0],[0,1]],[[0,0],[0,0]]]})", "cells: has 5 entries, expected 6 (one more than the 5 actions)"},
    {"OneCellForTwoUavs", R"({"cells": [[[0,0],[0,0]],[[1,0]],[[0,0],[0,0]],[[0,0],[0,1]],[[0,0],[0,0]],[[0,0],[0,0]]]})", "cells[1]: must hold 2 cells, one per UAV, not 1"},
    {"LoneCells", R"({"cells": [[0,0],[1,0],[0,0],[0,0],[0,0],[0,0]]})", "cells[0][0]: must be a cell [x, y], got 0"},
    {"CellOutside", R"({"cells": [[[0,0],[0,0]],[[1,0],[0,3]],[[0,0],[0,0]],[[0,0],[0,1]],[[0,0],[0,0]],[[0,0],[0,0]]]})", "cells[1][1]: cell (0, 3) is outside the 4x3 field"},
    {"LandedMissing", R"({"metrics": {"landed": null}})", "metrics.landed: is missing"},
    {"LandedMoreThanTheFleet", R"({"metrics": {"landed": 3}})", "metrics.landed: is 3, more than the 2 UAVs"},
    {"UavsMissing", R"({"metrics": {"uavs": null}})", "metrics.uavs: is missing"},
    {"UavsOneShort", R"({"metrics": {"uavs": [{"steps": 3, "collisions": 0, "visited": 1, "energy": 1, "returned": true, "reward": 0}]}})", "metrics.uavs: must hold 2 entries, one per UAV, not 1"},
    {"UavMetricMissing", R"({"metrics": {"uavs": [{"steps": 3, "collisions": 0, "visited": 1, "energy": 1, "returned": true, "reward": 0}, {"steps": 5, "collisions": 0, "visited": 1, "returned": true, "reward": 0}]}})", "metrics.uavs[1].energy: is missing"},
    {"UavUnknownMetric", R"({"metrics": {"uavs": [{"steps": 3, "collisions": 0, "visited": 1, "energy": 1, "returned": true, "reward": 0, "score": 1}, {}]}})", "metrics.uavs[0].score: unknown metric"},
    {"UavNegativeSteps", R"({"metrics": {"uavs": [{"steps": -3, "collisions": 0, "visited": 1, "energy": 1, "returned": true, "reward": 0}, {}]}})", "metrics.uavs[0].steps: must not be negative"},
    {"UavsNotArray", R"({"metrics": {"uavs": {}}})", "metrics.uavs: must be an array, got object"},
    {"UnknownMetric", R"({"metrics": {"makespan": 5}})", "metrics.makespan: unknown metric"},
    {"V3WithoutAFleet", R"({"scenario": {"format": "farlab-scenario/1", "fleet": null}})", R"(format: is "farlab-trajectory/3", but its scenario has no fleet (write "farlab-trajectory/1"))"},
    {"V3WithAFleetOfOne", R"({"scenario": {"fleet": {"size": 1}}})", R"(format: is "farlab-trajectory/3", but its scenario has no fleet (write "farlab-trajectory/1"))"},
    {"V2WithAFleet", R"({"format": "farlab-trajectory/2"})", R"(format: is "farlab-trajectory/2", but its scenario has a fleet of 2 UAVs (write "farlab-trajectory/3"))"},
    {"V1WithAFleet", R"({"format": "farlab-trajectory/1"})", R"(format: is "farlab-trajectory/1", but its scenario has a fleet of 2 UAVs (write "farlab-trajectory/3"))"},
    {"FleetInAV2Scenario", R"({"scenario": {"format": "farlab-scenario/2"}})", R"(scenario.fleet: needs format "farlab-scenario/3" (the file says "farlab-scenario/2"))"},
    {"FleetTooLarge", R"({"scenario": {"fleet": {"size": 9}}})", "scenario.fleet.size: is 9, outside 1..8"},
    {"WrongFormat", R"({"format": "farlab-trajectory/4"})", R"(format: expected "farlab-trajectory/1" or "farlab-trajectory/2" or "farlab-trajectory/3", got "farlab-trajectory/4")"},
};
// clang-format on

class FleetTrajectoryRejection : public ::testing::TestWithParam<BadInput> {};

TEST_P(FleetTrajectoryRejection, NamesFileFieldStepAndUav) {
  const BadInput& c = GetParam();
  nlohmann::json doc = nlohmann::json::parse(trajectory_to_json(two_uav_trajectory()).dump());
  doc.merge_patch(nlohmann::json::parse(c.patch));
  TempDir dir;
  const fs::path file = dir.path() / "bad.json";
  write_text(file, doc.dump(2));
  try {
    read_any_trajectory_file(file);
    FAIL() << "accepted:\n" << doc.dump(2);
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": " + c.expected);
    EXPECT_EQ(e.file, file.string());
  }
  EXPECT_EQ(dir.names(), std::vector<std::string>{"bad.json"});
}

INSTANTIATE_TEST_SUITE_P(Malformed, FleetTrajectoryRejection, ::testing::ValuesIn(kBadFleetTrajectories),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace farlab
