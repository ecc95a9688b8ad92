#include "sim/scenario_file.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include "sim/atomic_write.h"
#include "sim/file_error.h"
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
  TempDir() : testing::TempDir("farlab-scenario-file") {}
};

// SPEC section 5, verbatim.
constexpr const char* kSpecScenario = R"({ "format": "farlab-scenario/1",
  "name": "forest8-16-8-4-s3",
  "width": 8, "height": 8,
  "base": [0, 0],
  "fires": [[3, 4], [5, 1]],
  "obstacles": [[2, 2]],
  "pois": [[1, 5], [6, 6]],
  "params": { "d_high": 1.5, "d_mod": 3.0, "G": 4.0,
              "E_base": 0.055, "alpha": 0.011, "beta": 0.055, "CE": 10.0,
              "nlr_floor": 0, "terminate_on_collision": false,
              "max_steps": null } }
)";

Scenario spec_scenario() {
  Scenario s;
  s.name = "forest8-16-8-4-s3";
  s.fires = {{3, 4}, {5, 1}};
  s.obstacles = {{2, 2}};
  s.pois = {{1, 5}, {6, 6}};
  return s;
}

// Every kind of cell on an odd, non-square field, every parameter away from its default.
Scenario odd_scenario() {
  Scenario s;
  s.name = "odd 7x3, \"quoted\", ünïcödé, tab\t";
  s.width = 7;
  s.height = 3;
  s.base = {6, 2};
  s.fires = {{0, 0}, {3, 1}};
  s.obstacles = {{1, 2}, {5, 0}};
  s.pois = {{2, 0}, {6, 1}, {0, 2}, {4, 2}};
  s.params.d_high = 1.25;
  s.params.d_mod = std::exp(1.0);
  s.params.G = 3.3;
  s.params.E_base = 0.1 / 3;
  s.params.alpha = 0;
  s.params.beta = 1e-7;
  s.params.CE = 12.5;
  s.params.nlr_floor = 2;
  s.params.terminate_on_collision = true;
  s.params.max_steps = 99;
  return s;
}

// The largest field, crowded, with the most PoIs supported.
Scenario full_scenario() {
  Scenario s;
  s.name = "64x64";
  s.width = s.height = kMaxFieldSide;
  s.base = {32, 17};
  for (int i = 0; i < s.width * s.height; ++i) {
    const Cell c{i % s.width, i / s.width};
    if (c == s.base) continue;
    if (i % 7 == 1)
      s.fires.push_back(c);
    else if (i % 11 == 2)
      s.obstacles.push_back(c);
    else if (i % 5 == 3 && s.pois.size() < static_cast<std::size_t>(kMaxPois))
      s.pois.push_back(c);
  }
  s.params.max_steps = 5000;
  return s;
}

Scenario round_trip_through_file(const Scenario& s) {
  TempDir dir;
  const fs::path file = dir.path() / "scenario.json";
  write_scenario_file(file, s);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"scenario.json"});
  return read_scenario_file(file);
}

TEST(ScenarioFile, ReadsSpecExample) {
  const Scenario s = scenario_from_json(parse_json_text(kSpecScenario, "spec"), "spec");
  EXPECT_EQ(s, spec_scenario());
  EXPECT_EQ(s.params, Params{});
}

TEST(ScenarioFile, RoundTripsSpecExample) { EXPECT_EQ(round_trip_through_file(spec_scenario()), spec_scenario()); }

TEST(ScenarioFile, RoundTripsOddFieldWithEveryKindAndParams) {
  const Scenario s = odd_scenario();
  ASSERT_FALSE(find_scenario_problem(s));
  EXPECT_EQ(round_trip_through_file(s), s);
  EXPECT_EQ(scenario_from_json(scenario_to_json(s), "memory"), s);
}

TEST(ScenarioFile, RoundTripsLargestField) {
  const Scenario s = full_scenario();
  ASSERT_FALSE(find_scenario_problem(s));
  ASSERT_EQ(s.pois.size(), static_cast<std::size_t>(kMaxPois));
  EXPECT_EQ(round_trip_through_file(s), s);
}

TEST(ScenarioFile, RoundTripsDynamicsAsV2AndStaticAsV1) {
  Scenario s = spec_scenario();
  EXPECT_EQ(scenario_to_json(s)["format"], "farlab-scenario/1");
  s.dynamics = Dynamics{3, 0.45, Wind::SW, 2.5, 18446744073709551615u, true};
  const nlohmann::ordered_json j = scenario_to_json(s);
  EXPECT_EQ(j["format"], "farlab-scenario/2");
  EXPECT_EQ(j["dynamics"].dump(),
            R"({"every":3,"p_burn":0.45,"wind_to":"SW","wind_speed":2.5,"seed":18446744073709551615,"flee":true})");
  EXPECT_EQ(round_trip_through_file(s), s);
  for (std::uint64_t seed : {std::uint64_t{0}, (std::uint64_t{1} << 53) + 1, std::uint64_t{12345678901234567890u}}) {
    s.dynamics->seed = seed;
    EXPECT_EQ(round_trip_through_file(s).dynamics->seed, seed);
  }
}

TEST(ScenarioFile, RoundTripsAFleetAsV3AndAFleetOfOneAsBefore) {
  Scenario s = spec_scenario();
  s.fleet = 3;
  nlohmann::ordered_json j = scenario_to_json(s);
  EXPECT_EQ(j["format"], "farlab-scenario/3");
  EXPECT_EQ(j["fleet"].dump(), R"({"size":3})");
  EXPECT_EQ(round_trip_through_file(s), s);
  s.dynamics = Dynamics{};
  s.no_fly = {{7, 7}};
  EXPECT_EQ(scenario_to_json(s)["format"], "farlab-scenario/3");  // v2 features in a /3 file
  EXPECT_EQ(round_trip_through_file(s), s);
  s.fleet = kMaxFleet;
  EXPECT_EQ(round_trip_through_file(s), s);
  // One UAV is written as today, without a fleet: /2 here, the SPEC example's text for /1.
  s.fleet = 1;
  j = scenario_to_json(s);
  EXPECT_EQ(j["format"], "farlab-scenario/2");
  EXPECT_FALSE(j.contains("fleet"));
  Scenario one = spec_scenario();
  one.fleet = 1;
  EXPECT_EQ(to_file_text(scenario_to_json(one)), to_file_text(scenario_to_json(spec_scenario())));
}

TEST(ScenarioFile, AV3FileMayCarryAFleetOfOneOrNone) {
  nlohmann::json doc = nlohmann::json::parse(kSpecScenario);
  doc["format"] = "farlab-scenario/3";
  EXPECT_EQ(scenario_from_json(doc, "x"), spec_scenario());
  doc["fleet"] = {{"size", 1}};
  EXPECT_EQ(scenario_from_json(doc, "x"), spec_scenario());
  doc["fleet"]["size"] = 8;
  EXPECT_EQ(scenario_from_json(doc, "x").fleet, 8);
  doc["dynamics"] = {{"every", 4}};
  EXPECT_EQ(scenario_from_json(doc, "x").dynamics->every, 4);
}

TEST(ScenarioFile, DynamicsTakeSpecDefaultsAndSeedsAsText) {
  nlohmann::json doc = nlohmann::json::parse(kSpecScenario);
  doc["format"] = "farlab-scenario/2";
  doc["dynamics"] = nlohmann::json::object();
  EXPECT_EQ(scenario_from_json(doc, "x").dynamics, Dynamics{});
  EXPECT_EQ(scenario_from_json(doc, "x").dynamics->every, 10);
  EXPECT_EQ(scenario_from_json(doc, "x").dynamics->p_burn, 0.2);
  doc["dynamics"]["seed"] = "9007199254740993";  // 2^53 + 1, which a double cannot hold
  EXPECT_EQ(scenario_from_json(doc, "x").dynamics->seed, 9007199254740993u);
  doc.erase("dynamics");
  EXPECT_FALSE(scenario_from_json(doc, "x").dynamics.has_value());  // a /2 file may use no v2 feature
}

TEST(ScenarioFile, WritesSpecOrderTwoSpaceIndentCellsOnOneLine) {
  EXPECT_EQ(to_file_text(scenario_to_json(spec_scenario())), R"({
  "format": "farlab-scenario/1",
  "name": "forest8-16-8-4-s3",
  "width": 8,
  "height": 8,
  "base": [0, 0],
  "fires": [
    [3, 4],
    [5, 1]
  ],
  "obstacles": [
    [2, 2]
  ],
  "pois": [
    [1, 5],
    [6, 6]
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
}
)");
}

TEST(ScenarioFile, OptionalFieldsTakeDefaults) {
  const Scenario s = scenario_from_json(
      parse_json_text(R"({"format": "farlab-scenario/1", "width": 5, "height": 4, "fires": [], "obstacles": [],
                          "pois": [[4, 3]], "params": {"CE": 5, "max_steps": 12}})",
                      "partial"),
      "partial");
  Scenario expected;
  expected.width = 5;
  expected.height = 4;
  expected.pois = {{4, 3}};
  expected.params.CE = 5;
  expected.params.max_steps = 12;
  EXPECT_EQ(s, expected);
  EXPECT_EQ(s.name, "");
  EXPECT_EQ(s.base, (Cell{0, 0}));
}

TEST(ScenarioFile, AcceptsUtf8ByteOrderMark) {
  EXPECT_EQ(scenario_from_json(parse_json_text(std::string("\xEF\xBB\xBF") + kSpecScenario, "bom"), "bom"),
            spec_scenario());
}

// Shortest round-trip output is only useful if it really reads back to the same bits.
TEST(ScenarioFile, DoublesReadBackBitIdentical) {
  std::vector<double> values = {0.1,     1.0 / 3, 0.30000000000000004,      1e23,     9007199254740993.0, DBL_MAX,
                                DBL_MIN, 5e-324,  std::nextafter(1.0, 2.0), 2.5e-308, 123456789.125,      0.0};
  std::mt19937_64 bits(20240601);
  while (values.size() < 3000) {
    const double v = std::fabs(std::bit_cast<double>(bits()));
    if (std::isfinite(v) && v > 0) values.push_back(v);
  }
  for (double v : values) {
    Scenario s;
    s.params.G = v;
    s.params.beta = v;
    s.params.CE = v > 0 ? v : 1;
    const Scenario back = scenario_from_json(parse_json_text(to_file_text(scenario_to_json(s)), "d"), "d");
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back.params.G), std::bit_cast<std::uint64_t>(v)) << v;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back.params.CE), std::bit_cast<std::uint64_t>(s.params.CE)) << v;
  }
  Scenario negative_zero;
  negative_zero.params.alpha = -0.0;
  const Scenario back = scenario_from_json(parse_json_text(to_file_text(scenario_to_json(negative_zero)), "z"), "z");
  EXPECT_TRUE(std::signbit(back.params.alpha));
}

TEST(ScenarioFile, RefusesToWriteAnInvalidScenario) {
  TempDir dir;
  Scenario s = spec_scenario();
  s.pois.push_back({3, 4});
  try {
    write_scenario_file(dir.path() / "s.json", s);
    FAIL() << "wrote an invalid scenario";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "cannot write scenario: pois[2]: cell (3, 4) is already used by fires[0]");
  }
  EXPECT_TRUE(dir.names().empty());
}

TEST(ScenarioFile, ErrorHasFileFieldAndProblemParts) {
  const nlohmann::json j = nlohmann::json::parse(R"({"format": "farlab-scenario/1", "width": "8"})");
  try {
    scenario_from_json(j, "clipboard");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_STREQ(e.what(), "clipboard: width: must be an integer, got string");
    EXPECT_EQ(e.file, "clipboard");
    EXPECT_EQ(e.field, "width");
    EXPECT_EQ(e.problem, "must be an integer, got string");
  }
}

TEST(ScenarioFile, RejectsNonFiniteNumbersBuiltInCode) {
  nlohmann::json j = nlohmann::json::parse(kSpecScenario);
  j["params"]["CE"] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(
      {
        try {
          scenario_from_json(j, "memory");
        } catch (const FileError& e) {
          EXPECT_STREQ(e.what(), "memory: params.CE: must be a finite number, got inf");
          throw;
        }
      },
      FileError);
}

TEST(ScenarioFile, MissingFileOrFolderCannotBeOpened) {
  TempDir dir;
  const auto message = [](const fs::path& p) {
    try {
      read_scenario_file(p);
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(dir.path() / "absent.json"),
            (dir.path() / "absent.json").string() + ": cannot open: No such file or directory");
  EXPECT_EQ(message(dir.path()), dir.path().string() + ": cannot open: Is a directory");
  EXPECT_TRUE(dir.names().empty());
}

TEST(ScenarioFile, DeepNestingIsRejectedWithoutCrashing) {
  TempDir dir;
  const fs::path file = dir.path() / "deep.json";
  write_text(file, std::string(500000, '[') + std::string(500000, ']'));
  try {
    read_scenario_file(file);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(e.what(), file.string() + ": must be an object, got array");
  }
  write_text(file, std::string(500000, '['));
  EXPECT_THROW(read_scenario_file(file), FileError);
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
  nlohmann::json doc = nlohmann::json::parse(kSpecScenario);
  doc.merge_patch(nlohmann::json::parse(c.text));
  return doc.dump(2);
}

// Kept unwrapped so each case stays one line.
// clang-format off
const BadInput kBadScenarios[] = {
    {"WrongFormat", R"({"format": "farlab-scenario/9"})", R"(format: expected "farlab-scenario/1" or "farlab-scenario/2" or "farlab-scenario/3", got "farlab-scenario/9")"},
    {"MissingFormat", R"({"format": null})", R"(format: is missing (expected "farlab-scenario/1" or "farlab-scenario/2" or "farlab-scenario/3"))"},
    {"FormatNumber", R"({"format": 1})", R"(format: expected "farlab-scenario/1" or "farlab-scenario/2" or "farlab-scenario/3", got 1)"},
    {"TrajectoryFormat", R"({"format": "farlab-trajectory/1"})", R"(format: expected "farlab-scenario/1" or "farlab-scenario/2" or "farlab-scenario/3", got "farlab-trajectory/1")"},
    {"UnknownField", R"({"colour": "red"})", "colour: unknown field"},
    {"UnknownOddKey", R"({"a b": 1})", R"(["a b"]: unknown field)"},
    {"NameNumber", R"({"name": 3})", "name: must be a string, got 3"},
    {"MissingWidth", R"({"width": null})", "width: is missing"},
    {"MissingHeight", R"({"height": null})", "height: is missing"},
    {"MissingFires", R"({"fires": null})", "fires: is missing"},
    {"MissingObstacles", R"({"obstacles": null})", "obstacles: is missing"},
    {"MissingPois", R"({"pois": null})", "pois: is missing"},
    {"WidthString", R"({"width": "8"})", "width: must be an integer, got string"},
    {"WidthBool", R"({"width": true})", "width: must be an integer, got boolean"},
    {"WidthOne", R"({"width": 1})", "width: is 1, outside 2..64"},
    {"Width65", R"({"width": 65})", "width: is 65, outside 2..64"},
    {"HeightNegative", R"({"height": -3})", "height: is -3, outside 2..64"},
    {"WidthFraction", R"({"width": 3.5})", "width: must be an integer, got 3.5"},
    {"WidthIntegralFloat", R"({"width": 8.0})", "width: must be an integer, got 8.0"},
    {"WidthBeyondInt", R"({"width": 4294967296})", "width: must be an integer from -2147483648 to 2147483647, got 4294967296"},
    {"WidthBeyondInt64", R"({"format": "farlab-scenario/1", "width": 99999999999999999999, "height": 8, "fires": [], "obstacles": [], "pois": []})", "width: must be an integer from -2147483648 to 2147483647, got 1e+20", Text::Whole},
    {"FiresObject", R"({"fires": {}})", "fires: must be an array, got object"},
    {"CellNotPair", R"({"fires": [3]})", "fires[0]: must be a cell [x, y], got 3"},
    {"CellOneEntry", R"({"fires": [[3]]})", "fires[0]: must be a cell [x, y], got an array of 1 entry"},
    {"CellThreeEntries", R"({"fires": [[3, 4, 5]]})", "fires[0]: must be a cell [x, y], got an array of 3 entries"},
    {"CellOfStrings", R"({"pois": [["1", "5"]]})", "pois[0][0]: must be an integer, got string"},
    {"CellFraction", R"({"obstacles": [[2, 2.5]]})", "obstacles[0][1]: must be an integer, got 2.5"},
    {"CellNull", R"({"pois": [[1, 5], null]})", "pois[1]: must be a cell [x, y], got null"},
    {"BaseString", R"({"base": "top-left"})", "base: must be a cell [x, y], got string"},
    {"BaseOutside", R"({"base": [8, 0]})", "base: cell (8, 0) is outside the 8x8 field"},
    {"FireOutside", R"({"fires": [[3, 4], [5, 1], [9, 1]]})", "fires[2]: cell (9, 1) is outside the 8x8 field"},
    {"PoiNegative", R"({"pois": [[-1, 0]]})", "pois[0]: cell (-1, 0) is outside the 8x8 field"},
    {"OutsideOddField", R"({"width": 7, "height": 3, "fires": [[3, 4]]})", "fires[0]: cell (3, 4) is outside the 7x3 field"},
    {"DuplicateFire", R"({"fires": [[3, 4], [5, 1], [3, 4]]})", "fires[2]: cell (3, 4) is duplicated (also fires[0])"},
    {"FireOnBase", R"({"fires": [[0, 0]]})", "fires[0]: cell (0, 0) is already used by base"},
    {"ObstacleOnMovedBase", R"({"base": [2, 2]})", "obstacles[0]: cell (2, 2) is already used by base"},
    {"ObstacleOnFire", R"({"obstacles": [[5, 1]]})", "obstacles[0]: cell (5, 1) is already used by fires[1]"},
    {"PoiOnFire", R"({"pois": [[3, 4]]})", "pois[0]: cell (3, 4) is already used by fires[0]"},
    {"PoiOnObstacle", R"({"pois": [[1, 5], [2, 2]]})", "pois[1]: cell (2, 2) is already used by obstacles[0]"},
    {"ParamsNotObject", R"({"params": 5})", "params: must be an object, got 5"},
    {"CEZero", R"({"params": {"CE": 0}})", "params.CE: must be greater than 0"},
    {"CEString", R"({"params": {"CE": "10"}})", "params.CE: must be a number, got string"},
    {"EBaseNegative", R"({"params": {"E_base": -0.055}})", "params.E_base: must be greater than 0"},
    {"AlphaNegative", R"({"params": {"alpha": -0.011}})", "params.alpha: must not be negative"},
    {"BetaNegative", R"({"params": {"beta": -1}})", "params.beta: must not be negative"},
    {"GNegative", R"({"params": {"G": -4}})", "params.G: must not be negative"},
    {"DModBelowDHigh", R"({"params": {"d_mod": 1.0}})", "params.d_mod: must not be less than d_high"},
    {"DHighNegative", R"({"params": {"d_high": -1}})", "params.d_high: must not be negative"},
    {"NlrFloorFraction", R"({"params": {"nlr_floor": 0.5}})", "params.nlr_floor: must be an integer, got 0.5"},
    {"NlrFloorNegative", R"({"params": {"nlr_floor": -1}})", "params.nlr_floor: must not be negative"},
    {"TerminateNumber", R"({"params": {"terminate_on_collision": 1}})", "params.terminate_on_collision: must be true or false, got 1"},
    {"MaxStepsZero", R"({"params": {"max_steps": 0}})", "params.max_steps: must be at least 1 (or null)"},
    {"MaxStepsString", R"({"params": {"max_steps": "100"}})", "params.max_steps: must be an integer or null, got string"},
    {"MaxStepsFraction", R"({"params": {"max_steps": 10.5}})", "params.max_steps: must be an integer or null, got 10.5"},
    {"UnknownParam", R"({"params": {"E_bsae": 0.05}})", "params.E_bsae: unknown parameter"},
    {"NaN", R"({"format": "farlab-scenario/1", "width": NaN})", "not valid JSON: line 1, column 42: syntax error while parsing value - invalid literal", Text::Whole, Match::Prefix},
    {"Infinity", R"({"format": "farlab-scenario/1", "params": {"CE": Infinity}})", "not valid JSON: line 1, column 50: syntax error while parsing value - invalid literal; last read: '\"CE\": I'", Text::Whole, Match::Prefix},
    {"Overflow", R"({"format": "farlab-scenario/1", "params": {"CE": 1e400}})", "params.CE: number 1e400 is out of range", Text::Whole},
    {"OverflowInCell", R"({"format": "farlab-scenario/1", "fires": [[1, 2], [1, -1e400]]})", "fires[1][1]: number -1e400 is out of range", Text::Whole},
    {"DuplicateKey", R"({"format": "farlab-scenario/1", "width": 8, "width": 9})", "width: is given more than once", Text::Whole},
    {"DuplicateNestedKey", R"({"format": "farlab-scenario/1", "params": {"CE": 1, "CE": 2}})", "params.CE: is given more than once", Text::Whole},
    {"Truncated", R"({ "format": "farlab-scenario/1", "name": "forest8", "width": 8, "height": 8, "fires": [[3, 4], [5)", "not valid JSON: line 1, column 98: syntax error while parsing array - unexpected end of input; expected ']'", Text::Whole, Match::Prefix},
    {"TrailingText", R"({"format": "farlab-scenario/1"} x)", "not valid JSON: line 1, column 33: syntax error while parsing value - invalid literal", Text::Whole, Match::Prefix},
    {"Comment", "{\"format\": \"farlab-scenario/1\", // note\n}", "not valid JSON: line 1, column 33: syntax error while parsing object key", Text::Whole, Match::Prefix},
    {"MultiLineError", "{\n  \"format\": \"farlab-scenario/1\",\n  \"width\": ,\n}", "not valid JSON: line 3, column 12: syntax error while parsing value", Text::Whole, Match::Prefix},
    {"InvalidUtf8", "{\"format\": \"farlab-scenario/1\", \"name\": \"\xff\"}", "not valid JSON: line 1, column 42: syntax error while parsing value - invalid string: ill-formed UTF-8 byte", Text::Whole, Match::Prefix},
    {"Empty", "", "file is empty", Text::Whole},
    {"OnlyWhitespace", " \n ", "not valid JSON: line 2, column 2: syntax error while parsing value - unexpected end of input", Text::Whole, Match::Prefix},
    {"NotObject", "[]", "must be an object, got array", Text::Whole},
    {"TopLevelString", R"("farlab-scenario/1")", "must be an object, got string", Text::Whole},
    {"DynamicsInV1", R"({"dynamics": {"every": 5}})", "dynamics: needs format \"farlab-scenario/2\" (the file says \"farlab-scenario/1\")"},
    {"DynamicsEveryZero", R"({"format": "farlab-scenario/2", "dynamics": {"every": 0}})", "dynamics.every: must be at least 1"},
    {"DynamicsEveryFraction", R"({"format": "farlab-scenario/2", "dynamics": {"every": 2.5}})", "dynamics.every: must be an integer, got 2.5"},
    {"DynamicsPBurnAboveOne", R"({"format": "farlab-scenario/2", "dynamics": {"p_burn": 1.5}})", "dynamics.p_burn: must be a number from 0 to 1"},
    {"DynamicsPBurnNegative", R"({"format": "farlab-scenario/2", "dynamics": {"p_burn": -0.1}})", "dynamics.p_burn: must be a number from 0 to 1"},
    {"DynamicsUnknownWind", R"({"format": "farlab-scenario/2", "dynamics": {"wind_to": "NNE"}})", "dynamics.wind_to: unknown direction \"NNE\" (expected N, NE, E, SE, S, SW, W or NW)"},
    {"DynamicsWindLowercase", R"({"format": "farlab-scenario/2", "dynamics": {"wind_to": "se"}})", "dynamics.wind_to: unknown direction \"se\" (expected N, NE, E, SE, S, SW, W or NW)"},
    {"DynamicsNegativeWindSpeed", R"({"format": "farlab-scenario/2", "dynamics": {"wind_speed": -1}})", "dynamics.wind_speed: must not be negative"},
    {"DynamicsNegativeSeed", R"({"format": "farlab-scenario/2", "dynamics": {"seed": -1}})", "dynamics.seed: must be an integer from 0 to 18446744073709551615 (a number or a string), got -1"},
    {"DynamicsFractionalSeed", R"({"format": "farlab-scenario/2", "dynamics": {"seed": 1.5}})", "dynamics.seed: must be an integer from 0 to 18446744073709551615 (a number or a string), got 1.5"},
    {"DynamicsSeedBeyond64Bits", R"({"format": "farlab-scenario/2", "dynamics": {"seed": 18446744073709551616}})", "dynamics.seed: must be an integer from 0 to 18446744073709551615 (a number or a string), got 1.8446744073709552e+19"},
    {"DynamicsSeedText", R"({"format": "farlab-scenario/2", "dynamics": {"seed": "12a"}})", "dynamics.seed: must be an integer from 0 to 18446744073709551615 (a number or a string), got \"12a\""},
    {"DynamicsSeedTextBeyond64Bits", R"({"format": "farlab-scenario/2", "dynamics": {"seed": "18446744073709551616"}})", "dynamics.seed: must be an integer from 0 to 18446744073709551615 (a number or a string), got \"18446744073709551616\""},
    {"DynamicsFleeNumber", R"({"format": "farlab-scenario/2", "dynamics": {"flee": 1}})", "dynamics.flee: must be true or false, got 1"},
    {"DynamicsUnknownKey", R"({"format": "farlab-scenario/2", "dynamics": {"spread": 0.3}})", "dynamics.spread: unknown field"},
    {"DynamicsNotObject", R"({"format": "farlab-scenario/2", "dynamics": 7})", "dynamics: must be an object, got 7"},
    {"FleetInV1", R"({"fleet": {"size": 2}})", "fleet: needs format \"farlab-scenario/3\" (the file says \"farlab-scenario/1\")"},
    {"FleetOfOneInV1", R"({"fleet": {"size": 1}})", "fleet: needs format \"farlab-scenario/3\" (the file says \"farlab-scenario/1\")"},
    {"FleetInV2", R"({"format": "farlab-scenario/2", "fleet": {"size": 2}})", "fleet: needs format \"farlab-scenario/3\" (the file says \"farlab-scenario/2\")"},
    {"FleetSizeZero", R"({"format": "farlab-scenario/3", "fleet": {"size": 0}})", "fleet.size: is 0, outside 1..8"},
    {"FleetSizeNine", R"({"format": "farlab-scenario/3", "fleet": {"size": 9}})", "fleet.size: is 9, outside 1..8"},
    {"FleetSizeString", R"({"format": "farlab-scenario/3", "fleet": {"size": "2"}})", "fleet.size: must be an integer, got string"},
    {"FleetSizeFraction", R"({"format": "farlab-scenario/3", "fleet": {"size": 2.5}})", "fleet.size: must be an integer, got 2.5"},
    {"FleetSizeMissing", R"({"format": "farlab-scenario/3", "fleet": {}})", "fleet.size: is missing"},
    {"FleetUnknownKey", R"({"format": "farlab-scenario/3", "fleet": {"size": 2, "speed": 1}})", "fleet.speed: unknown field"},
    {"FleetNotObject", R"({"format": "farlab-scenario/3", "fleet": 2})", "fleet: must be an object, got 2"},
    {"DynamicsTicksTooOften", R"({"format": "farlab-scenario/2", "params": {"E_base": 1e-6}, "dynamics": {"every": 1}})", "dynamics.every: the fire could tick 10000001 times in one episode, more than the 20000 supported: raise every or set params.max_steps"},
};
// clang-format on

class ScenarioRejection : public ::testing::TestWithParam<BadInput> {};

TEST_P(ScenarioRejection, NamesFileFieldAndProblem) {
  const BadInput& c = GetParam();
  TempDir dir;
  const fs::path file = dir.path() / "bad.json";
  write_text(file, file_text(c));
  try {
    read_scenario_file(file);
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

INSTANTIATE_TEST_SUITE_P(Malformed, ScenarioRejection, ::testing::ValuesIn(kBadScenarios),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

// write_file_atomically

TEST(AtomicWrite, TargetAppearsCompleteWithNoTemporaryLeft) {
  TempDir dir;
  const fs::path file = dir.path() / "out.json";
  std::string contents(3 << 20, 'x');
  for (std::size_t i = 0; i < contents.size(); i += 97) contents[i] = '\n';
  write_file_atomically(file, contents);
  EXPECT_EQ(read_text(file), contents);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"out.json"});
}

TEST(AtomicWrite, ReplacesAnExistingFileKeepingItsPermissions) {
  TempDir dir;
  const fs::path file = dir.path() / "out.json";
  write_text(file, "old contents that are longer than the new");
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write);
  write_file_atomically(file, "new");
  EXPECT_EQ(read_text(file), "new");
  EXPECT_EQ(fs::status(file).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"out.json"});
}

TEST(AtomicWrite, MissingFolderThrowsAndLeavesNothing) {
  TempDir dir;
  const fs::path file = dir.path() / "missing" / "out.json";
  try {
    write_file_atomically(file, "data");
    FAIL();
  } catch (const std::system_error& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": cannot write: No such file or directory");
    EXPECT_EQ(e.code(), std::errc::no_such_file_or_directory);
  }
  EXPECT_TRUE(dir.names().empty());
}

TEST(AtomicWrite, FailedRenameRemovesTheTemporary) {
  TempDir dir;
  const fs::path folder = dir.path() / "taken";
  fs::create_directory(folder);
  fs::create_directory(folder / "child");  // a non-empty folder cannot be replaced by a file
  EXPECT_THROW(write_file_atomically(folder, "data"), std::system_error);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"taken"});
  EXPECT_TRUE(fs::is_directory(folder / "child"));
}

}  // namespace
}  // namespace farlab
