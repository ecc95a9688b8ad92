// The programs and fleets' files (SPEC section 10): generate --fleet, train and evaluate on a
// fleet, evaluate's exit 2 naming the joint step and the UAV, and read_episode_input on /3 files.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <string>

#include "headless/command.h"
#include "headless/episode_input.h"
#include "sim/file_error.h"
#include "sim/generation.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"
#include "tests/headless/run_program.h"
#include "tests/sim/ascii_field.h"
#include "tests/sim/temp_dir.h"

namespace farlab {
namespace {

constexpr Action N = Action::North, E = Action::East, S = Action::South, W = Action::West, L = Action::Land;

JointAction joint(std::initializer_list<Action> actions) {
  JointAction j{};
  std::copy(actions.begin(), actions.end(), j.begin());
  return j;
}

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

void write_json(const std::filesystem::path& path, const nlohmann::json& j) { std::ofstream(path) << j.dump(2); }

class FleetFiles : public ::testing::Test {
 protected:
  testing::ProgramResult run(const std::string& args) {
    return testing::run_headless(args, (dir_.path() / "stderr").string());
  }
  std::string path(const std::string& name) const { return (dir_.path() / name).string(); }

  // Two UAVs take a PoI each; UAV 0 lands in joint step 3, UAV 1 in joint step 5.
  FleetTrajectory two_uavs() const {
    Scenario s = testing::ascii_field({"BP..", "P...", "...."});
    s.fleet = 2;
    const Field field(s);
    return make_trajectory(
        field, "hand",
        replay_fleet(field, {{joint({E, S}), joint({W, N}), joint({L, S}), joint({N, N}), joint({N, L})}}));
  }
  // The two UAVs' file, written by sim and read back as JSON to tamper with.
  nlohmann::json two_uavs_file() const {
    write_trajectory_file(path("t.json"), two_uavs());
    return read_json(path("t.json"));
  }

  testing::TempDir dir_{"farlab-fleet-files"};
};

TEST_F(FleetFiles, GenerateAFleetWritesAV3Scenario) {
  const auto r = run("generate --preset forest8 --pois 16 --seed 7 --fleet 3 -o " + path("f.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_json(path("f.json"))["format"], "farlab-scenario/3");
  Scenario expected = generate_preset_scenario(*find_preset("forest8"), {16, 8, 4}, 7);
  expected.fleet = 3;
  EXPECT_EQ(read_scenario_file(path("f.json")), expected);
  // A fleet of one is the file of today, to the byte.
  ASSERT_EQ(run("generate --preset forest8 --pois 16 --seed 7 --fleet 1 -o " + path("one.json")).status, 0);
  ASSERT_EQ(run("generate --preset forest8 --pois 16 --seed 7 -o " + path("lone.json")).status, 0);
  EXPECT_EQ(testing::read_text(path("one.json")), testing::read_text(path("lone.json")));
  EXPECT_EQ(read_json(path("one.json"))["format"], "farlab-scenario/1");
}

TEST_F(FleetFiles, GenerateABadFleetExitsTwoAndWritesNothing) {
  for (const std::string k : {"0", "9", "-1", "2.5", "x"}) {
    const auto r = run("generate --preset forest8 --fleet " + k + " -o " + path("f.json"));
    EXPECT_EQ(r.status, 2) << k;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << k << ": " << r.err;
    EXPECT_NE(r.err.find("--fleet"), std::string::npos) << r.err;
    EXPECT_EQ(dir_.names(), std::vector<std::string>{"stderr"}) << k;
  }
}

TEST_F(FleetFiles, TrainOnAFleetWritesAV3FlightThatEvaluates) {
  ASSERT_EQ(run("generate --size 5x5 --pois 3 --fires 1 --seed 2 --fleet 2 -o " + path("f.json")).status, 0);
  const auto trained =
      run("train --scenario " + path("f.json") + " --planner qlearning --episodes 40 --out " + path("run"));
  ASSERT_EQ(trained.status, 0) << trained.err;
  const nlohmann::json t = read_json(path("run/trajectory.json"));
  EXPECT_EQ(t["format"], "farlab-trajectory/3");
  ASSERT_FALSE(t["actions"].empty());
  EXPECT_EQ(t["actions"][0].get<std::string>().size(), 2u);
  EXPECT_EQ(t["cells"][0].size(), 2u);
  const nlohmann::json m = read_json(path("run/metrics.json"));
  ASSERT_TRUE(m.contains("landed")) << m.dump();
  EXPECT_EQ(m["uavs"].size(), 2u);
  // The flight the file holds is the one metrics.json reports, as evaluate replays it.
  const auto evaluated = run("evaluate --trajectory " + path("run/trajectory.json"));
  ASSERT_EQ(evaluated.status, 0) << evaluated.err;
  const nlohmann::json replayed = nlohmann::json::parse(evaluated.out);
  for (const auto& [key, value] : replayed.items()) EXPECT_EQ(m[key], value) << key;
  EXPECT_EQ(replayed["uavs"], t["metrics"]["uavs"]);
  const FleetTrajectory read = std::get<FleetTrajectory>(read_any_trajectory_file(path("run/trajectory.json")));
  EXPECT_EQ(read.planner, "qlearning");
  EXPECT_EQ(read.metrics.fleet.steps, static_cast<int>(read.actions.size()));
}

TEST_F(FleetFiles, EvaluateChecksAFleetsFile) {
  two_uavs_file();
  const auto r = run("evaluate --trajectory " + path("t.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(r.out);
  EXPECT_EQ(m["steps"], 5);
  EXPECT_EQ(m["landed"], 2);
  EXPECT_EQ(m["uavs"][0]["steps"], 3);
  EXPECT_EQ(m["uavs"][1]["steps"], 5);
  EXPECT_EQ(m["coverage"], 1.0);
}

TEST_F(FleetFiles, EvaluateABadJointStepExitsTwoNamingTheFileTheStepAndTheUav) {
  const nlohmann::json good = two_uavs_file();
  const std::pair<const char*, const char*> cases[] = {
      {"NN", R"(actions[3]: joint step 4: UAV 0 is done flying (it landed), but has "N" (expected "-"))"},
      {"--", R"(actions[3]: joint step 4: UAV 1 is still flying, but has "-")"},
      {"N", R"(actions[3]: joint step 4: "N" is not 2 letters (one per UAV, "-" for a UAV done flying))"},
  };
  for (const auto& [letters, message] : cases) {
    nlohmann::json t = good;
    t["actions"][3] = letters;
    write_json(path("t.json"), t);
    const auto r = run("evaluate --trajectory " + path("t.json"));
    EXPECT_EQ(r.status, 2) << letters;
    EXPECT_EQ(r.err, "farlab-headless: " + path("t.json") + ": " + message + "\n");
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST_F(FleetFiles, EvaluateATamperedFleetIsExitOneNamingTheUav) {
  nlohmann::json t = two_uavs_file();
  t["metrics"]["uavs"][1]["steps"] = 4;
  write_json(path("t.json"), t);
  const auto r = run("evaluate --trajectory " + path("t.json"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(path("t.json") + ": metrics.uavs[1].steps: file has 4, replay gives 5"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("disagrees with the replay"), std::string::npos);
}

TEST_F(FleetFiles, EvaluateAFleetOverOtherRealisations) {
  Scenario s = generate_preset_scenario(*find_preset("forest8"), {16, 8, 4}, 3);
  s.dynamics = Dynamics{4, 0.1, Wind::S, 4.0, 11, true};
  s.fleet = 2;
  const Field field(s);
  std::vector<JointAction> flight(7, joint({E, S}));
  flight.push_back(joint({L, L}));
  write_trajectory_file(path("t.json"), make_trajectory(field, "hand", replay_fleet(field, flight)));
  const auto r = run("evaluate --trajectory " + path("t.json") + " --realisations 5");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out["metrics"]["uavs"].size(), 2u);
  EXPECT_EQ(out["realisations"]["seeds"], nlohmann::json::parse("[12, 16]"));
  double lost = 0;
  for (std::uint64_t seed = 12; seed <= 16; ++seed) {
    Scenario other = s;
    other.dynamics->seed = seed;
    lost += replay_fleet(Field(other), flight).metrics.fleet.lost;
  }
  EXPECT_DOUBLE_EQ(out["realisations"]["lost"]["mean"].get<double>(), lost / 5);
}

TEST_F(FleetFiles, EpisodeInputReplaysAFleetOnce) {
  const FleetTrajectory t = two_uavs();
  write_trajectory_file(path("t.json"), t);
  const headless::EpisodeInput in = headless::read_episode_input("", path("t.json"));
  ASSERT_TRUE(in.is_fleet());
  EXPECT_EQ(in.planner, "hand");
  EXPECT_EQ(in.fleet, replay_fleet(*in.field, t.actions));
  EXPECT_EQ(in.fleet.steps(), 5);
  EXPECT_EQ(in.episode.steps(), 0);  // the lone record holds the start only
  ASSERT_EQ(in.episode.states.size(), 1u);
  // With the scenario it was flown on, and without a trajectory: the fleet on the base.
  write_scenario_file(path("s.json"), t.scenario);
  EXPECT_EQ(headless::read_episode_input(path("s.json"), path("t.json")).fleet, in.fleet);
  const headless::EpisodeInput start = headless::read_episode_input(path("s.json"), "");
  ASSERT_TRUE(start.is_fleet());
  EXPECT_EQ(start.fleet.states.size(), 1u);
  EXPECT_EQ(start.fleet.size(), 2);
}

TEST_F(FleetFiles, EpisodeInputRefusesAFleetThatDisagreesOrAnotherScenario) {
  nlohmann::json t = two_uavs_file();
  t["metrics"]["landed"] = 1;
  write_json(path("bad.json"), t);
  EXPECT_THROW(headless::read_episode_input("", path("bad.json")), headless::UsageError);
  t["actions"][3] = "NN";
  write_json(path("bad.json"), t);
  EXPECT_THROW(headless::read_episode_input("", path("bad.json")), FileError);
  Scenario other = two_uavs().scenario;
  other.fleet = 3;
  write_scenario_file(path("s.json"), other);
  EXPECT_THROW(headless::read_episode_input(path("s.json"), path("t.json")), headless::UsageError);
}

TEST_F(FleetFiles, EpisodeInputOfALoneUavHasNoFleet) {
  const Field field(testing::ascii_field({"BP..", "P...", "...."}));
  write_trajectory_file(path("t.json"), make_trajectory(field, "hand", replay(field, {{E, W, L}})));
  const headless::EpisodeInput in = headless::read_episode_input("", path("t.json"));
  EXPECT_FALSE(in.is_fleet());
  EXPECT_EQ(in.episode.steps(), 3);
  EXPECT_TRUE(in.fleet.states.empty());
}

}  // namespace
}  // namespace farlab
