#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "sim/forecast_file.h"
#include "sim/scenario_file.h"
#include "tests/sim/ascii_field.h"
#include "tests/sim/temp_dir.h"

namespace farlab {
namespace {

TEST(ForecastFile, HoldsSpecSectionElevensShape) {
  Scenario s = testing::ascii_field({"B...", "..F.", "P..O", "...P"});
  s.dynamics = Dynamics{.every = 2, .p_burn = 0.4, .seed = 3};
  const Field field(s);
  EpisodeState now = start_episode(field);
  now.visited.insert(1);
  const Forecast f = forecast_fire(Present(field, now), {.members = 50, .ticks = 3, .seed = 7});
  testing::TempDir dir("farlab-forecast-file");
  write_forecast_file(dir.path() / "forecast.json", s, f);
  std::ifstream in(dir.path() / "forecast.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["format"], "farlab-forecast/1");
  EXPECT_EQ(scenario_from_json(j["scenario"], "forecast.json"), s);
  EXPECT_EQ(j["from_step"], 0);
  EXPECT_EQ(j["from_tick"], 0);
  EXPECT_EQ(j["members"], 50);
  EXPECT_EQ(j["forecast_seed"], 7);
  EXPECT_EQ(j["ticks"], nlohmann::json::array({1, 2, 3}));
  ASSERT_EQ(j["p_burning"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(j["p_burning"][i].size(), 4u);
    for (int y = 0; y < 4; ++y) {
      ASSERT_EQ(j["p_burning"][i][y].size(), 4u);
      for (int x = 0; x < 4; ++x) EXPECT_EQ(j["p_burning"][i][y][x].get<double>(), f.p_burning(i + 1, y * 4 + x));
    }
    EXPECT_EQ(j["p_burning"][i][1][2], 1.0);  // the fire source
    EXPECT_EQ(j["p_burning"][i][2][3], 0.0);  // the obstacle
  }
  ASSERT_EQ(j["pois"].size(), 1u);  // PoI 1 is visited: only PoI 0 waits
  EXPECT_EQ(j["pois"][0]["index"], 0);
  ASSERT_EQ(j["pois"][0]["p_lost"].size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(j["pois"][0]["p_lost"][i].get<double>(), f.p_lost(0, i + 1));
  EXPECT_EQ(dir.names(), std::vector<std::string>{"forecast.json"});
}

}  // namespace
}  // namespace farlab
