#include <gtest/gtest.h>

#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/json_writer.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

constexpr Action E = Action::East, S = Action::South, W = Action::West, N = Action::North, L = Action::Land;

Scenario shaped() { return testing::ascii_field({"B.PX", ".F.X", "P..X", "XXXX"}); }

// The one-line message of a file the reader rejects.
std::string rejection(const nlohmann::json& json, bool trajectory = false) {
  try {
    if (trajectory)
      trajectory_from_json(json, "t.json");
    else
      scenario_from_json(json, "s.json");
  } catch (const FileError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(NoFlyFiles, AScenarioWithNoFlyCellsIsVersion2AndReadsBack) {
  const nlohmann::ordered_json j = scenario_to_json(shaped());
  EXPECT_EQ(j["format"], "farlab-scenario/2");
  EXPECT_EQ(j["no_fly"].size(), 7u);
  EXPECT_EQ(scenario_from_json(parse_json_text(to_file_text(j), "s"), "s"), shaped());
}

TEST(NoFlyFiles, AScenarioWithoutIsStillVersion1) {
  const nlohmann::ordered_json j = scenario_to_json(testing::ascii_field({"B.P", ".F."}));
  EXPECT_EQ(j["format"], "farlab-scenario/1");
  EXPECT_FALSE(j.contains("no_fly"));
}

TEST(NoFlyFiles, ReaderRejectsNoFlyInVersion1AndBadNoFlyCells) {
  nlohmann::json j = nlohmann::json::parse(scenario_to_json(shaped()).dump());
  j["format"] = "farlab-scenario/1";
  EXPECT_EQ(rejection(j), "s.json: no_fly: needs format \"farlab-scenario/2\" (the file says \"farlab-scenario/1\")");
  j["format"] = "farlab-scenario/4";
  EXPECT_EQ(rejection(j),
            "s.json: format: expected \"farlab-scenario/1\" or \"farlab-scenario/2\" or \"farlab-scenario/3\", got "
            "\"farlab-scenario/4\"");
  j["format"] = "farlab-scenario/2";
  j["no_fly"][0] = {2, 0};  // the PoI's cell
  EXPECT_EQ(rejection(j), "s.json: no_fly[0]: cell (2, 0) is already used by pois[0]");
  j["no_fly"][0] = {4, 0};
  EXPECT_EQ(rejection(j), "s.json: no_fly[0]: cell (4, 0) is outside the 4x4 field");
}

TEST(NoFlyFiles, ATrajectoryOnAShapedFieldIsVersion2AndReplays) {
  const Field field(shaped());
  const std::vector<Action> actions = {E, E, E, W, W, W, S, S, N, N, L};  // E into no-fly (3, 0): stays
  const Trajectory t = make_trajectory(field, "hand", replay(field, actions));
  EXPECT_EQ(t.cells[3], (Cell{2, 0}));
  const nlohmann::ordered_json j = trajectory_to_json(t);
  EXPECT_EQ(j["format"], "farlab-trajectory/2");
  const Trajectory back = trajectory_from_json(parse_json_text(to_file_text(j), "t"), "t");
  EXPECT_EQ(back, t);
  EXPECT_TRUE(trajectory_disagreements(back, replay(Field(back.scenario), back.actions)).empty());

  nlohmann::json v1 = nlohmann::json::parse(j.dump());
  v1["format"] = "farlab-trajectory/1";
  EXPECT_EQ(rejection(v1, true),
            "t.json: format: is \"farlab-trajectory/1\", but its scenario has dynamics or no-fly cells (write "
            "\"farlab-trajectory/2\")");
}

}  // namespace
}  // namespace farlab
