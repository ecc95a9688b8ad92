#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "planners/generalist/candidate_features.h"
#include "planners/generalist/generalist_model.h"
#include "planners/learning_speed.h"
#include "sim/generation.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"
#include "tests/headless/run_program.h"
#include "tests/planners/builtin_values.h"

namespace farlab {
namespace {

namespace fs = std::filesystem;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("farlab-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  testing::ProgramResult run(const std::string& args) {
    return testing::run_headless(args, (dir_ / "stderr").string());
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::size_t files_besides_stderr() const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) n += e.path().filename() != "stderr";
    return n;
  }

  fs::path dir_;
};

TEST_F(Cli, GenerateWritesThePresetField) {
  const auto r = run("generate --preset forest8 --pois 16 --seed 7 -o " + path("f.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_scenario_file(path("f.json")), generate_preset_scenario(*find_preset("forest8"), {16, 8, 4}, 7));
}

TEST_F(Cli, GenerateAnySize) {
  const auto r = run("generate --size 9x5 --pois 6 --fires 3 --obstacles 2 --seed 3 -o " + path("f.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Scenario s = read_scenario_file(path("f.json"));
  EXPECT_EQ(s.width, 9);
  EXPECT_EQ(s.height, 5);
  EXPECT_EQ(s.pois.size(), 6u);
  EXPECT_EQ(s.fires.size(), 3u);
  EXPECT_EQ(s.obstacles.size(), 2u);
}

TEST_F(Cli, GenerateBadFlagsExitTwoAndWriteNothing) {
  for (const std::string args :
       {"--preset forest9 --pois 16", "--preset forest8 --pois 5", "--size 9y5 --pois 2", "--size 1x5 --pois 1",
        "--size 3x3 --pois 9", "--preset forest8 --seed x", "--preset forest8 --size 8x8", ""}) {
    const auto r = run("generate " + args + " -o " + path("f.json"));
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_EQ(files_besides_stderr(), 0u) << args;
  }
}

TEST_F(Cli, GenerateIntoAMissingFolderExitsTwo) {
  const auto r = run("generate --preset forest8 -o " + path("no/such/f.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
}

TEST_F(Cli, TrainMakesTheMissingFoldersOfItsRunFolder) {
  ASSERT_EQ(run("generate --size 4x4 --pois 2 --fires 1 --seed 1 -o " + path("f.json")).status, 0);
  const auto made = run("train --scenario " + path("f.json") + " --planner oracle --out " + path("runs/oracle"));
  EXPECT_EQ(made.status, 0) << made.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(path("runs/oracle/trajectory.json")));
  const auto under_a_file =
      run("train --scenario " + path("f.json") + " --planner oracle --out " + path("f.json/oracle"));
  EXPECT_EQ(under_a_file.status, 2);
  EXPECT_NE(under_a_file.err.find("is not a folder"), std::string::npos) << under_a_file.err;
}

TEST_F(Cli, TrainSaysWhetherItsNumbersAreTheSameOnAnyMachine) {
  ASSERT_EQ(run("generate --size 4x4 --pois 2 --fires 1 --seed 1 -o " + path("f.json")).status, 0);
  const auto reproducibility = [&](const std::string& budget) {
    const auto r = run("train --scenario " + path("f.json") + " --planner qlearning " + budget + " --out " + path("q"));
    EXPECT_EQ(r.status, 0) << r.err;
    std::ifstream in(path("q/run.json"));
    return nlohmann::json::parse(in).at("reproducibility");
  };
  EXPECT_EQ(reproducibility("--episodes 50")["same_on_any_machine"], true);
  const nlohmann::json timed = reproducibility("--episodes 50 --seconds 30");
  EXPECT_EQ(timed["same_on_any_machine"], false);
  EXPECT_NE(timed["because"].get<std::string>().find("time budget of 30 s"), std::string::npos) << timed;
}

TEST_F(Cli, TheOraclesFlightSaysWhatItMaximises) {
  // Its return can be below Q-learning's with the same CR and EC, which reads as a bug unless
  // the output says that the return is not what it maximises.
  ASSERT_EQ(run("generate --size 4x4 --pois 2 --fires 1 --seed 1 -o " + path("f.json")).status, 0);
  const auto oracle = run("train --scenario " + path("f.json") + " --planner oracle --out " + path("o"));
  EXPECT_NE(oracle.out.find("then the fewest steps, not the return; its preset `return` maximises the return"),
            std::string::npos)
      << oracle.out;
  const auto learner =
      run("train --scenario " + path("f.json") + " --planner qlearning --episodes 20 --out " + path("q"));
  EXPECT_EQ(learner.out.find("not the return"), std::string::npos) << learner.out;
}

TEST_F(Cli, GenerateNamesTheProblem) {
  EXPECT_EQ(run("generate --preset forest8 --pois 5").err,
            "farlab-headless: --pois 5: forest8 has configurations with 16, 8, 4 PoIs\n");
}

// A hand-built trajectory on a 3x3 field: base (0, 0), PoI (1, 0) far from any fire (LR).
nlohmann::json hand_built_trajectory() {
  return nlohmann::json::parse(R"({
    "format": "farlab-trajectory/1",
    "scenario": {"format": "farlab-scenario/1", "name": "hand", "width": 3, "height": 3, "base": [0, 0],
                 "fires": [], "obstacles": [[0, 1]], "pois": [[1, 0]]},
    "planner": "hand",
    "actions": ["E", "W", "S", "L"],
    "cells": [[0, 0], [1, 0], [0, 0], [0, 0], [0, 0]],
    "metrics": {"coverage": 1.0, "safety": 0.75, "energy": 0.9714, "steps": 4, "collisions": 1,
                "returned": true, "reward": 2.038888888888889}})");
}
// By hand: E visits the LR PoI (+0.5, energy 0.066); W blind (-0.15/9); S into the obstacle
// (-4/9, energy 0.11); L on the base (+2). Energy used 0.066 + 0.055 + 0.11 + 0.055 = 0.286.

void write_json(const std::string& path, const nlohmann::json& j) { std::ofstream(path) << j.dump(2); }

TEST_F(Cli, EvaluateAgreesWithAHandBuiltTrajectory) {
  write_json(path("t.json"), hand_built_trajectory());
  const auto r = run("evaluate --trajectory " + path("t.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto m = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(m["energy"].get<double>(), 0.9714);
  EXPECT_DOUBLE_EQ(m["reward"].get<double>(), 0.5 - 0.15 / 9 - 4.0 / 9 + 2.0);
  EXPECT_EQ(m["collisions"].get<int>(), 1);
}

TEST_F(Cli, EvaluateRejectsTamperedMetrics) {
  auto t = hand_built_trajectory();
  t["metrics"]["coverage"] = 0.5;
  write_json(path("t.json"), t);
  const auto r = run("evaluate --trajectory " + path("t.json"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("metrics.coverage: file has 0.5, replay gives 1"), std::string::npos) << r.err;
}

TEST_F(Cli, EvaluateRejectsTamperedCells) {
  auto t = hand_built_trajectory();
  t["cells"][2] = {1, 1};
  write_json(path("t.json"), t);
  const auto r = run("evaluate --trajectory " + path("t.json"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cells[2]: file has (1, 1), replay gives (0, 0)"), std::string::npos) << r.err;
}

TEST_F(Cli, EvaluateRejectsActionsAfterTheEnd) {
  auto t = hand_built_trajectory();
  t["actions"].push_back("E");
  t["cells"].push_back({1, 0});
  write_json(path("t.json"), t);
  EXPECT_EQ(run("evaluate --trajectory " + path("t.json")).status, 1);
}

TEST_F(Cli, EvaluateBadFileExitsTwo) {
  std::ofstream(path("t.json")) << "{";
  const auto r = run("evaluate --trajectory " + path("t.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(path("t.json")), std::string::npos);
  EXPECT_EQ(run("evaluate --trajectory " + path("missing.json")).status, 2);
  EXPECT_EQ(run("evaluate").status, 2);
}

TEST_F(Cli, GenerateADynamicForest12FieldInOneCommand) {
  const auto r =
      run("generate --preset forest12 --seed 4 --every 10 --p-burn 0.3 --wind-to SE --wind-speed 5 "
          "--fire-seed 18446744073709551615 --flee -o " +
          path("f.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Scenario s = read_scenario_file(path("f.json"));
  ASSERT_TRUE(s.dynamics.has_value());
  EXPECT_EQ(*s.dynamics, (Dynamics{10, 0.3, Wind::SE, 5.0, 18446744073709551615u, true}));
  Scenario plain = s;
  plain.dynamics.reset();
  EXPECT_EQ(plain, generate_preset_scenario(*find_preset("forest12"), {64, 32, 16}, 4));
  // --dynamic alone: SPEC's defaults, the fire seed from --seed.
  ASSERT_EQ(run("generate --preset forest8 --seed 9 --dynamic -o " + path("d.json")).status, 0);
  EXPECT_EQ(read_scenario_file(path("d.json")).dynamics, (Dynamics{10, 0.2, Wind::E, 0.0, 9, false}));
}

TEST_F(Cli, GenerateBadDynamicsExitTwoAndWriteNothing) {
  for (const std::string args : {"--every 0", "--p-burn 1.5", "--p-burn -0.1", "--wind-to NNE", "--wind-speed -2",
                                 "--fire-seed -1", "--fire-seed 1.5", "--every x"}) {
    const auto r = run("generate --preset forest8 " + args + " -o " + path("f.json"));
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_EQ(files_besides_stderr(), 0u) << args;
  }
  EXPECT_EQ(run("generate --preset forest8 --p-burn 2").err,
            "farlab-headless: --p-burn: must be a number from 0 to 1\n");
}

// A dynamic field's flight written by sim, then tampered with: every change is exit 1.
class CliDynamic : public Cli {
 protected:
  nlohmann::json flown() {
    Scenario s = generate_preset_scenario(*find_preset("forest8"), {16, 8, 4}, 3);
    s.dynamics = Dynamics{4, 0.1, Wind::S, 4.0, 11, true};
    const Field field(s);
    std::vector<Action> actions;  // along the top rows and back: 8 of the 16 PoIs are lost
    for (char c : std::string("EEEEEEESWWWWWWSEEEEEESWWWWWWNNNL")) actions.push_back(*action_from_letter({&c, 1}));
    write_trajectory_file(path("t.json"), make_trajectory(field, "hand", replay(field, actions)));
    std::ifstream in(path("t.json"));
    return nlohmann::json::parse(in);
  }
};

TEST_F(CliDynamic, EvaluateChecksAndTamperingIsExitOne) {
  const nlohmann::json t = flown();
  EXPECT_EQ(t["format"], "farlab-trajectory/2");
  const auto ok = run("evaluate --trajectory " + path("t.json"));
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(nlohmann::json::parse(ok.out)["lost"], t["metrics"]["lost"]);

  auto cells = t;
  cells["cells"][5] = {7, 7};
  auto actions = t;
  actions["actions"][3] = actions["actions"][3] == "N" ? "S" : "N";
  auto lost = t;
  lost["metrics"]["lost"] = t["metrics"]["lost"].get<int>() + 1;
  auto fire = t;
  fire["scenario"]["dynamics"]["p_burn"] = 1.0;  // a fire that spreads faster than the one flown
  for (const auto& [name, tampered] : {std::pair<const char*, const nlohmann::json*>{"cells", &cells},
                                       {"actions", &actions},
                                       {"lost", &lost},
                                       {"p_burn", &fire}}) {
    write_json(path("t.json"), *tampered);
    const auto r = run("evaluate --trajectory " + path("t.json"));
    EXPECT_EQ(r.status, 1) << name << ": " << r.err;
    EXPECT_NE(r.err.find("disagrees with the replay"), std::string::npos) << name;
  }
  EXPECT_NE(run("evaluate --trajectory " + path("t.json")).err.find("metrics."), std::string::npos);
}

TEST_F(CliDynamic, EvaluateOverOtherRealisations) {
  const nlohmann::json t = flown();
  const auto r = run("evaluate --trajectory " + path("t.json") + " --realisations 20");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out["metrics"], nlohmann::json::parse(run("evaluate --trajectory " + path("t.json")).out));
  const auto& real = out["realisations"];
  EXPECT_EQ(real["count"], 20);
  EXPECT_EQ(real["seeds"], nlohmann::json::parse("[12, 31]"));
  // The mean of seed 12 .. 31's losses, flown here one by one.
  Trajectory read = read_trajectory_file(path("t.json"));
  double sum = 0;
  for (std::uint64_t seed = 12; seed <= 31; ++seed) {
    read.scenario.dynamics->seed = seed;
    sum += replay(Field(read.scenario), read.actions).metrics.lost;
  }
  EXPECT_DOUBLE_EQ(real["lost"]["mean"].get<double>(), sum / 20);
  EXPECT_GE(real["coverage"]["std"].get<double>(), 0);
  EXPECT_EQ(run("evaluate --trajectory " + path("t.json") + " --realisations 0").status, 2);
}

TEST_F(CliDynamic, TrainWritesTheLostPoisAndTheVisitsPerClass) {
  const nlohmann::json t = flown();
  write_json(path("s.json"), t["scenario"]);
  ASSERT_EQ(run("train --scenario " + path("s.json") + " --planner oracle --out " + path("run")).status, 0);
  std::ifstream in(path("run/metrics.json"));
  const nlohmann::json m = nlohmann::json::parse(in);
  const nlohmann::json flight = nlohmann::json::parse(run("evaluate --trajectory " + path("run/trajectory.json")).out);
  ASSERT_TRUE(m.contains("lost")) << m.dump();
  EXPECT_EQ(m["lost"], flight["lost"]);
  EXPECT_TRUE(m.contains("visited")) << m.dump();
}

TEST_F(Cli, EvaluateRealisationsNeedADynamicField) {
  write_json(path("t.json"), hand_built_trajectory());
  const auto r = run("evaluate --trajectory " + path("t.json") + " --realisations 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("static field"), std::string::npos) << r.err;
}

TEST_F(Cli, HelpForEverySubcommand) {
  for (const std::string sub : {"generate", "evaluate", "bench", "demo"}) {
    const auto r = run(sub + " --help");
    EXPECT_EQ(r.status, 0) << sub;
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
  }
  EXPECT_NE(run("--help").out.find("evaluate"), std::string::npos);
  EXPECT_EQ(run("frobnicate").status, 2);
}

// A PNG's width and height, from its IHDR chunk; zeros if the file is not a PNG.
std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[24] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  if (!in || std::string(reinterpret_cast<char*>(head + 1), 3) != "PNG") return {0, 0};
  const auto be32 = [&](int at) {
    return std::uint32_t{head[at]} << 24 | std::uint32_t{head[at + 1]} << 16 | std::uint32_t{head[at + 2]} << 8 |
           head[at + 3];
  };
  return {be32(16), be32(20)};
}

TEST_F(Cli, DemoTrainsAndWritesTheFlightAndItsFigure) {
  const auto r = run("demo --seed 2 --out " + path("demo"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("forest8-16-8-4-s2"), std::string::npos);
  EXPECT_NE(r.out.find("qlearning (tuned)  CR "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("oracle (exact)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote " + path("demo/figure6.png")), std::string::npos) << r.out;
  EXPECT_EQ(png_size(path("demo/figure6.png")), std::make_pair(1024u, 1024u));
  EXPECT_EQ(read_scenario_file(path("demo/field.json")),
            generate_preset_scenario(*find_preset("forest8"), {16, 8, 4}, 2));
  EXPECT_EQ(read_trajectory_file(path("demo/trajectory.json")).planner, "qlearning");
  // The commands to look further with run this very program as typed (it need not be on PATH).
  const std::size_t further = r.out.find("look further:\n");
  ASSERT_NE(further, std::string::npos) << r.out;
  std::istringstream lines(r.out.substr(further));
  std::string line, program;
  std::getline(lines, line);
  int commands = 0;
  while (lines >> program && std::getline(lines, line)) {
    EXPECT_TRUE(std::filesystem::equivalent(program, FARLAB_HEADLESS)) << program;
    ++commands;
  }
  EXPECT_EQ(commands, 4);
}

TEST_F(Cli, DemoRefusesABadFolderAndWritesNothing) {
  std::ofstream(path("file")) << "x";
  for (const std::string& out : {path("no/such/demo"), path("file")}) {
    const auto r = run("demo --out " + out);
    EXPECT_EQ(r.status, 2) << out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("--out " + out), std::string::npos) << r.err;
    EXPECT_EQ(files_besides_stderr(), 1u) << out;
  }
}

// SPEC section 8: a text map to a scenario and back, and the same field as a PNG.
TEST_F(Cli, ImportThenExportGivesTheSameMap) {
  const std::string map = "B..XX\n.P.XX\n..FP.\nXX.P.\n";
  std::ofstream(path("valley.txt")) << map;
  auto r = run("import " + path("valley.txt") + " -o " + path("valley.json") + " --params '{\"CE\": 12}'");
  ASSERT_EQ(r.status, 0) << r.err;
  const Scenario s = read_scenario_file(path("valley.json"));
  EXPECT_EQ(s.name, "valley");
  EXPECT_EQ(s.params.CE, 12);
  EXPECT_EQ(s.no_fly.size(), 6u);
  r = run("export " + path("valley.json") + " -o " + path("back.txt"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(path("back.txt"));
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), map);
  ASSERT_EQ(run("export " + path("valley.json") + " -o " + path("valley.png")).status, 0);
  ASSERT_EQ(
      run("import " + path("valley.png") + " -o " + path("from-png.json") + " --name valley --params '{\"CE\": 12}'")
          .status,
      0);
  EXPECT_EQ(read_scenario_file(path("from-png.json")), s);
}

TEST_F(Cli, ImportRejectsBadMapsWithLineAndColumnAndWritesNothing) {
  std::ofstream(path("bad.txt")) << "B..\n.Q.\n";
  auto r = run("import " + path("bad.txt") + " -o " + path("out.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "farlab-headless: " + path("bad.txt") +
                       ": line 2, column 2: unknown character 'Q' (a cell is one of . F # P B X)\n");
  std::ofstream(path("two.txt")) << "B..\n..B\n";
  r = run("import " + path("two.txt") + " -o " + path("out.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("line 2, column 3: a second base"), std::string::npos) << r.err;
  r = run("export " + path("two.txt") + " -o " + path("out.bmp"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "farlab-headless: " + path("out.bmp") + ": a map file ends in .txt (text) or .png (one pixel a cell)\n");
  EXPECT_EQ(run("import " + path("bad.txt") + " -o " + path("out.json") + " --params '{\"CE\": -1}'").status, 2);
  EXPECT_EQ(run("export " + path("missing.json") + " -o " + path("out.txt")).status, 2);
  EXPECT_EQ(files_besides_stderr(), 2u);  // the two maps
}

TEST_F(Cli, GenerateDrawsAPresetRowInsideAShape) {
  std::ofstream(path("shape.txt")) << "XXXX......\nXXX.......\nX...B.....\n..........\n..........\n"
                                      "..........\n..........\n........XX\n.......XXX\n......XXXX\n";
  const auto r =
      run("generate --shape " + path("shape.txt") + " --preset forest8 --pois 8 --seed 3 -o " + path("f.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Scenario s = read_scenario_file(path("f.json"));
  EXPECT_EQ(s.name, "shape-8-4-2-s3");
  EXPECT_EQ(s.base, (Cell{4, 2}));
  EXPECT_EQ(s.no_fly.size(), 17u);
  EXPECT_EQ(s.pois.size(), 8u);
  EXPECT_EQ(s.fires.size(), 4u);
  EXPECT_EQ(s.obstacles.size(), 2u);
}

// train --describe: the values a run would train with, as JSON, without a scenario or training.
// What train --describe prints for these values.
nlohmann::json describe_json(const PlannerValues& values) {
  return {{"planner", values.planner()}, {"preset", values.preset()}, {"values", values.to_json()}};
}

TEST_F(Cli, DescribeEveryPlannerAndPresetPrintsItsValues) {
  for (const PlannerInfo& info : testing::builtin_registry().all()) {
    for (const PlannerPreset& preset : info.presets) {
      SCOPED_TRACE(info.name + " " + preset.name);
      const auto r = run("train --planner " + info.name + " --preset " + preset.name + " --describe");
      ASSERT_EQ(r.status, 0) << r.err;
      const nlohmann::json printed = nlohmann::json::parse(r.out);
      EXPECT_EQ(printed, describe_json(info.values(preset.name)));
      EXPECT_EQ(printed["values"].size(), info.parameters->size());
    }
    // No --preset: the default, the first.
    const auto r = run("train --planner " + info.name + " --describe");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["preset"], info.presets.front().name);
  }
  EXPECT_EQ(files_besides_stderr(), 0u);
}

TEST_F(Cli, DescribeSetValuesOverrideThePreset) {
  const auto r = run("train --planner ddqn --preset paper --set hidden_units=16 --set keep_best=true --describe");
  ASSERT_EQ(r.status, 0) << r.err;
  PlannerValues values = testing::values_of("ddqn", "paper");
  values.set("hidden_units", "16");
  values.set("keep_best", "true");
  const nlohmann::json printed = nlohmann::json::parse(r.out);
  EXPECT_EQ(printed, describe_json(values));
  EXPECT_EQ(printed["values"]["hidden_units"], 16);
  EXPECT_EQ(printed["values"]["learning_rate"], 0.6);  // the paper preset's
}

TEST_F(Cli, DescribeUnknownPresetOrParameterIsOneLineAndExitTwo) {
  const struct {
    std::string args, says;
  } bad[] = {
      {"--planner ga --preset fast --describe", "ga: unknown preset 'fast' (known: tuned, paper)"},
      {"--planner ga --set speed=3 --describe", "--set speed: unknown parameter (this planner has: generations, "},
      {"--planner ga --set population=1 --describe", "--set population: must be an integer from 2 to 1000000"},
      {"--planner nope --describe", "unknown planner 'nope'"},
      // Without --describe too, before any scenario is read or anything written.
      {"--planner qlearning --preset fast --scenario missing.json --out " + path("run"),
       "qlearning: unknown preset 'fast'"},
  };
  for (const auto& b : bad) {
    SCOPED_TRACE(b.args);
    const auto r = run("train " + b.args);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find(b.says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_EQ(files_besides_stderr(), 0u);
}

// train-generalist: a model file the generalist reads, recording the command that made it; the
// same command makes the same file.
TEST_F(Cli, TrainGeneralistWritesTheSameModelForTheSameCommand) {
  for (const char* name : {"a.json", "b.json"}) {
    const auto r = run("train-generalist --fields 4 --epochs 2 --hidden 4 --seed 3 --out " + path(name));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const GeneralistModel model = GeneralistModel::read(path("a.json"));
  EXPECT_EQ(model.layers(), (std::vector<int>{kFeatureCount, 4, 4, 1}));
  EXPECT_NE(model.training.at("command").get<std::string>().find("--fields 4 --seed 3 --epochs 2 --hidden 4"),
            std::string::npos);
  std::ifstream a(path("a.json")), b(path("b.json"));
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
  const auto bad = run("train-generalist --fields 4 --out " + path("none/m.json"));
  EXPECT_EQ(bad.status, 2);
}

// learning-speed: the stated field and planner seeds, each run as train_until_all_rescued measures it.
TEST_F(Cli, LearningSpeedMeasuresEachSeedOnTheStatedField) {
  const auto r =
      run("learning-speed --planners qlearning --preset-of qlearning=tuned-no-polish --field forest8 --pois 4 "
          "--field-seed 3 --seeds 2 --every 20 --out " +
          path("speed.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(path("speed.json"));
  const nlohmann::json doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["format"], "farlab-learning-speed/1");
  EXPECT_EQ(doc["field"]["preset"], "forest8");
  EXPECT_EQ(doc["field"]["seed"], 3);
  ASSERT_EQ(doc["learners"].size(), 1u);
  const nlohmann::json& q = doc["learners"][0];
  EXPECT_EQ(q["preset"], "tuned-no-polish");
  EXPECT_EQ(q["parameters"]["polish"], false);
  ASSERT_EQ(q["per_seed"].size(), 2u);
  const Preset& forest8 = *find_preset("forest8");
  const auto field =
      std::make_shared<const Field>(generate_preset_scenario(forest8, *find_configuration(forest8, 4), 3));
  for (std::uint64_t seed : {1u, 2u}) {
    const auto planner = testing::builtin_registry().make("qlearning", field, seed, "tuned-no-polish");
    const LearningSpeed expected = train_until_all_rescued(*planner, {}, 20, {}, {});
    const nlohmann::json& got = q["per_seed"][seed - 1];
    EXPECT_EQ(got["seed"], seed);
    EXPECT_EQ(got["reached"], expected.reached);
    EXPECT_EQ(got["episodes"], expected.episodes);
    EXPECT_EQ(got["checkpoints"], expected.checkpoints);
  }
  EXPECT_EQ(q["reached"], 2);
}

TEST_F(Cli, LearningSpeedRefusesBadRequestsAndWritesNothing) {
  for (const std::string& args : {
           "learning-speed --field forest8 --pois 5 --out " + path("s.json"),  // no such configuration
           "learning-speed --field forest9 --out " + path("s.json"),           // no such preset
           "learning-speed --planners ddqn --preset-of ddqn=paper --out " +
               path("s.json"),                                                  // no kept best: no checkpoints
           "learning-speed --planners qlearning --out " + path("none/s.json"),  // no such folder
       }) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(files_besides_stderr(), 0u) << args;
  }
}

}  // namespace
}  // namespace farlab
