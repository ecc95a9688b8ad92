// SPEC section 7's test vectors (shared/vectors/dynamics.json, copied to tests/sim/vectors):
// SplitMix64's finaliser, u(seed, k, c), and two small fields tick by tick.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/episode_record.h"
#include "sim/fire_random.h"
#include "sim/scenario_file.h"
#include "sim/world.h"

namespace farlab {
namespace {

const nlohmann::json& vectors() {
  static const nlohmann::json v = [] {
    std::ifstream in(std::string(FARLAB_SIM_VECTORS) + "/dynamics.json");
    std::stringstream text;
    text << in.rdbuf();
    return nlohmann::json::parse(text.str());
  }();
  return v;
}

std::uint64_t u64(const nlohmann::json& text) { return std::stoull(text.get<std::string>()); }
double real(const nlohmann::json& text) { return std::strtod(text.get<std::string>().c_str(), nullptr); }
Cell cell(const nlohmann::json& pair) { return {pair[0].get<int>(), pair[1].get<int>()}; }

TEST(DynamicsVectors, SplitMix64Finaliser) {
  ASSERT_FALSE(vectors()["mix"].empty());
  for (const auto& v : vectors()["mix"]) EXPECT_EQ(mix(u64(v["x"])), u64(v["mix"])) << v["x"];
}

TEST(DynamicsVectors, UniformNumbersBitForBit) {
  ASSERT_FALSE(vectors()["uniform"].empty());
  for (const auto& v : vectors()["uniform"])
    EXPECT_EQ(fire_uniform(u64(v["seed"]), v["k"].get<std::uint64_t>(), v["c"].get<std::uint64_t>()), real(v["u"]))
        << v["seed"] << " " << v["k"] << " " << v["c"];
}

// Replays each field's flight and compares the fire (sorted by (x, y)), the PoIs and the UAV after
// every tick, then the metrics.
TEST(DynamicsVectors, FieldsTickByTick) {
  ASSERT_EQ(vectors()["fields"].size(), 2u);
  for (const auto& v : vectors()["fields"]) {
    const Field field(scenario_from_json(v["scenario"], "vectors"));
    std::vector<Action> actions;
    for (const auto& a : v["actions"]) actions.push_back(*action_from_letter(a.get<std::string>()));
    const EpisodeRecord episode = replay(field, actions);
    ASSERT_EQ(episode.steps(), static_cast<int>(actions.size()));
    for (const auto& tick : v["ticks"]) {
      const int after = tick["after_step"].get<int>();
      SCOPED_TRACE(v["scenario"]["name"].get<std::string>() + " after step " + std::to_string(after));
      const EpisodeState& s = episode.states[after];
      EXPECT_EQ(s.tick, after / field.tick_every());
      EXPECT_EQ(field.cell(s.cell), cell(tick["uav"]));
      std::vector<Cell> fire, expected_fire;
      for (int x = 0; x < field.width(); ++x)
        for (int y = 0; y < field.height(); ++y)
          if (burning(field, s, field.index({x, y}))) fire.push_back({x, y});
      for (const auto& c : tick["fire"]) expected_fire.push_back(cell(c));
      EXPECT_EQ(fire, expected_fire);
      ASSERT_EQ(tick["pois"].size(), static_cast<std::size_t>(field.poi_count()));
      for (int p = 0; p < field.poi_count(); ++p)
        EXPECT_EQ(field.cell(poi_cell(field, s, p)), cell(tick["pois"][p])) << "PoI " << p;
    }
    const auto& m = v["metrics"];
    EXPECT_EQ(episode.metrics.coverage, m["coverage"].get<double>());
    EXPECT_EQ(episode.metrics.lost, m["lost"].get<int>());
    EXPECT_EQ(episode.metrics.steps, m["steps"].get<int>());
    EXPECT_NEAR(episode.metrics.reward, m["reward"].get<double>(), 1e-12);
  }
}

}  // namespace
}  // namespace farlab
