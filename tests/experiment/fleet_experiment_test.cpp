// experiment --fleet (SPEC section 10): each fleet size a set of rows, its lines carrying the
// fleet's metrics, the report's fleet table and figure; a fleet of one flies as the lone UAV.
#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "tests/headless/run_program.h"

namespace farlab {
namespace {

namespace fs = std::filesystem;

const std::string kGrid =
    "experiment --presets forest8 --pois 4 --planners qlearning,oracle --budget qlearning=2000 --seeds 2 --jobs 2";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<nlohmann::json> read_lines(const fs::path& p) {
  std::vector<nlohmann::json> out;
  std::istringstream lines(read_text(p));
  for (std::string line; std::getline(lines, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

class FleetExperiment : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("farlab-fleet-experiment-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  testing::ProgramResult run(const std::string& args) {
    return testing::run_headless(args, (dir_ / "stderr").string());
  }

  fs::path dir_;
};

TEST_F(FleetExperiment, EachFleetSizeIsARowSetWithTheFleetsMetricsTableAndFigure) {
  const auto fleets = run(kGrid + " --fleet 1,2 --out " + (dir_ / "fleets").string());
  ASSERT_EQ(fleets.status, 0) << fleets.err;
  const auto lone = run(kGrid + " --out " + (dir_ / "lone").string());
  ASSERT_EQ(lone.status, 0) << lone.err;

  // By (planner, seed): the lone UAV's lines, which know nothing of fleets.
  std::map<std::pair<std::string, std::uint64_t>, nlohmann::json> alone;
  for (const nlohmann::json& j : read_lines(dir_ / "lone" / "results.jsonl")) {
    EXPECT_FALSE(j.contains("fleet")) << j;
    alone[{j["planner"], j["seed"]}] = j;
  }
  ASSERT_EQ(alone.size(), 4u);
  EXPECT_EQ(read_text(dir_ / "lone" / "table4.csv").find(",fleet\n"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "lone" / "fleet.md"));
  EXPECT_FALSE(fs::exists(dir_ / "lone" / "fleet_forest8.png"));

  const std::vector<nlohmann::json> lines = read_lines(dir_ / "fleets" / "results.jsonl");
  ASSERT_EQ(lines.size(), 8u);  // 2 sizes x 2 seeds x 2 planners
  std::map<int, int> per_size;
  for (const nlohmann::json& j : lines) {
    const int k = j["fleet"]["size"];
    ++per_size[k];
    ASSERT_EQ(j["fleet"]["uavs"].size(), static_cast<std::size_t>(k)) << j;
    int landed = 0, visited = 0, steps = 0, collisions = 0;
    double energy = 0;
    for (const nlohmann::json& u : j["fleet"]["uavs"]) {
      landed += u["returned"].get<bool>();
      visited += u["visited"].get<int>();
      steps += u["steps"].get<int>();
      collisions += u["collisions"].get<int>();
      energy += u["energy"].get<double>();
      // No UAV flies longer than the fleet's makespan.
      EXPECT_LE(u["steps"].get<int>(), j["steps"].get<int>()) << j;
    }
    // The fleet's metrics are its UAVs' (SPEC section 10).
    EXPECT_EQ(j["fleet"]["landed"], landed) << j;
    EXPECT_EQ(j["returned"], landed == k) << j;
    EXPECT_DOUBLE_EQ(j["coverage"].get<double>(), visited / 4.0) << j;
    EXPECT_EQ(j["collisions"], collisions) << j;
    EXPECT_DOUBLE_EQ(j["safety"].get<double>(), static_cast<double>(steps - collisions) / steps) << j;
    EXPECT_NEAR(j["energy"].get<double>(), energy / k, 1e-15) << j;
    EXPECT_FALSE(j.contains("front") || j.contains("best_return")) << j;
    if (k == 1) {
      // A fleet of one flies as the lone UAV, to the last bit.
      const nlohmann::json& a = alone.at({j["planner"], j["seed"]});
      for (const char* key : {"coverage", "safety", "energy", "steps", "collisions", "returned", "reward"})
        EXPECT_EQ(j[key], a[key]) << key << ": " << j << " against " << a;
    }
  }
  EXPECT_EQ(per_size, (std::map<int, int>{{1, 4}, {2, 4}}));

  const std::string md = read_text(dir_ / "fleets" / "fleet.md");
  EXPECT_NE(md.find("| Environment | PoI, fires, obstacles | planner | preset | 1 UAVs: seeds | 1: rescued | 1: lost | "
                    "1: makespan | 1: EC | 1: landed | 2 UAVs: seeds | 2: rescued |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| Forest 8 (8x8) | 4, 2, 0 | qlearning | tuned | 2 | "), std::string::npos) << md;
  EXPECT_NE(md.find("|  |  | oracle | best | 2 | "), std::string::npos) << md;
  const std::string csv = read_text(dir_ / "fleets" / "fleet.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;  // the header, 2 planners x 2 sizes
  EXPECT_NE(csv.find("forest8,4,2,0,,qlearning,tuned,false,true,2,2,"), std::string::npos) << csv;
  const std::string table = read_text(dir_ / "fleets" / "table4.md");
  EXPECT_NE(table.find("| qlearning | tuned, fleet of 2 | 2 |"), std::string::npos) << table;
  EXPECT_NE(read_text(dir_ / "fleets" / "table4.csv").find(",fleet\n"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "fleets" / "fleet_forest8.png"));
  EXPECT_TRUE(fs::exists(dir_ / "fleets" / "fig7.png"));

  const nlohmann::json manifest = nlohmann::json::parse(read_text(dir_ / "fleets" / "manifest.json"));
  EXPECT_EQ(manifest["fleets"]["sizes"], (nlohmann::json{1, 2}));
  EXPECT_FALSE(nlohmann::json::parse(read_text(dir_ / "lone" / "manifest.json")).contains("fleets"));

  // The sizes identify jobs: a resume with another size runs that size's jobs only.
  const auto more = run(kGrid + " --fleet 1 --fleet 3 --resume --out " + (dir_ / "fleets").string());
  ASSERT_EQ(more.status, 0) << more.err;
  EXPECT_NE(more.out.find("8 jobs planned, 4 already in results.jsonl, 4 run now"), std::string::npos) << more.out;
  EXPECT_EQ(read_lines(dir_ / "fleets" / "results.jsonl").size(), 12u);
}

TEST_F(FleetExperiment, UnseenFiresAreFlownByTheFleet) {
  const auto r =
      run("experiment --presets forest8 --pois 4 --planners qlearning,oracle --budget qlearning=2000 --seeds 1 "
          "--every 5 --p-burn 0.3 --unseen 3 --fleet 2 --jobs 2 --out " +
          (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<nlohmann::json> lines = read_lines(dir_ / "out" / "results.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  for (const nlohmann::json& j : lines) {
    EXPECT_EQ(j["fleet"]["size"], 2) << j;
    EXPECT_EQ(j["ceiling"]["count"], 3) << j;
    // A fleet's ceiling is not proven the best until the oracle plans fleets.
    EXPECT_EQ(j["ceiling"]["exact"], false) << j;
    if (j["planner"] == "qlearning") {
      EXPECT_EQ(j["unseen"]["count"], 3) << j;
    }
  }
  EXPECT_TRUE(fs::exists(dir_ / "out" / "fleet.md"));
  EXPECT_NE(read_text(dir_ / "out" / "dynamic.md").find("tuned, fresh fires, fleet of 2"), std::string::npos);
}

TEST_F(FleetExperiment, BadFleetSizesExitTwoWithOneLine) {
  for (const std::string fleet : {"--fleet 0", "--fleet 9", "--fleet 2,2", "--fleet two"}) {
    const auto r = run(kGrid + " " + fleet + " --out " + (dir_ / "out").string());
    EXPECT_EQ(r.status, 2) << fleet << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << fleet << ": " << r.err;
    EXPECT_NE(r.err.find("--fleet"), std::string::npos) << fleet << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
}  // namespace farlab
