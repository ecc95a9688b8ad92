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

Scenario forest8() { return generate_preset_scenario(*find_preset("forest8"), {8, 4, 2}, 3); }

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// A flight out and back over a free neighbour of the base, then L: landing at once dominates it.
std::vector<Action> out_and_back(const Field& field) {
  for (auto [out, back] : {std::pair{Action::East, Action::West}, std::pair{Action::South, Action::North}}) {
    const int to = field.target(field.base_index(), out);
    if (to >= 0 && !field.closed()[to] && field.poi_at(to) < 0) return {out, back, Action::Land};
  }
  return {};
}

TEST(FrontCommand, WritesTheFrontAndPlacesEachFlight) {
  testing::TempDir dir("farlab-front-command");
  const Scenario s = forest8();
  const Field field(s);
  write_scenario_file(dir.path() / "f.json", s);
  const std::vector<Action> wander = out_and_back(field);
  ASSERT_FALSE(wander.empty());
  write_trajectory_file(dir.path() / "land.json", make_trajectory(field, "lander", replay(field, {{Action::Land}})));
  write_trajectory_file(dir.path() / "wander.json", make_trajectory(field, "wanderer", replay(field, wander)));
  const auto r = testing::run_headless(
      "front --scenario " + (dir.path() / "f.json").string() + " --trajectory " + (dir.path() / "land.json").string() +
          " --trajectory " + (dir.path() / "wander.json").string() + " -o " + (dir.path() / "out").string(),
      (dir.path() / "stderr").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(dir.path() / "out" / "front.json");
  EXPECT_EQ(j["format"], "farlab-front/1");
  EXPECT_EQ(scenario_from_json(j["scenario"], "front.json"), s);
  EXPECT_EQ(j["exact"], true);
  EXPECT_EQ(j["objectives"], nlohmann::json::array({"coverage", "energy", "hr_first"}));
  EXPECT_EQ(j["reference_point"]["hr_first"], 182);
  EXPECT_GT(j["hypervolume"].get<double>(), 0);
  ASSERT_GE(j["points"].size(), 2u);
  // The first point visits every PoI (this battery reaches all 8); each point's flight replays to it.
  EXPECT_EQ(j["points"][0]["coverage"], 1.0);
  for (const auto& p : j["points"]) {
    std::vector<Action> actions;
    for (const auto& letter : p["actions"]) actions.push_back(*action_from_letter(letter.get<std::string>()));
    const Metrics m = replay(field, actions).metrics;
    EXPECT_TRUE(m.returned);
    EXPECT_EQ(m.coverage, p["coverage"].get<double>());
    EXPECT_EQ(m.energy, p["energy"].get<double>());
    if (p["hr_first"].is_null())
      EXPECT_FALSE(m.rescue_step[0]);
    else
      EXPECT_EQ(m.rescue_step[0], p["hr_first"].get<double>());
  }
  ASSERT_EQ(j["flights"].size(), 2u);
  EXPECT_EQ(j["flights"][0]["planner"], "lander");
  EXPECT_EQ(j["flights"][0]["standing"], "on_front");
  EXPECT_TRUE(j["flights"][0]["hr_first"].is_null());
  EXPECT_EQ(j["flights"][0]["hypervolume_ratio"], 0.0);  // no HR visit: it spans nothing
  EXPECT_EQ(j["flights"][1]["standing"], "dominated");
  std::ifstream png(dir.path() / "out" / "front.png", std::ios::binary);
  std::string magic(8, '\0');
  png.read(magic.data(), 8);
  EXPECT_EQ(magic, "\x89PNG\r\n\x1a\n");
}

TEST(FrontCommand, BadInputExitsTwoWithOneLineAndWritesNothing) {
  testing::TempDir dir("farlab-front-command");
  Scenario spreading = forest8();
  spreading.dynamics = Dynamics{.every = 2, .p_burn = 0.3, .seed = 5};
  write_scenario_file(dir.path() / "spreading.json", spreading);
  write_scenario_file(dir.path() / "many.json", generate_preset_scenario(*find_preset("forest10"), {32, 16, 8}, 1));
  write_scenario_file(dir.path() / "f.json", forest8());
  const Scenario other = generate_preset_scenario(*find_preset("forest8"), {8, 4, 2}, 4);
  const Field other_field(other);
  write_trajectory_file(dir.path() / "other.json",
                        make_trajectory(other_field, "lander", replay(other_field, {{Action::Land}})));
  const std::string d = dir.path().string() + "/";
  const std::pair<std::string, std::string> cases[] = {
      {"--scenario " + d + "spreading.json", "static field"},
      {"--scenario " + d + "many.json", "at most 16"},
      {"--scenario " + d + "f.json --trajectory " + d + "other.json", "differs from --scenario"},
      {"--scenario " + d + "missing.json", "missing.json"},
  };
  for (const auto& [args, says] : cases) {
    const auto r = testing::run_headless("front " + args + " -o " + d + "out", d + "stderr");
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "out")) << args;
  }
}

}  // namespace
}  // namespace farlab
