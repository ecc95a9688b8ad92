#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "headless/command.h"
#include "tests/headless/run_program.h"

namespace farlab {
namespace {

namespace fs = std::filesystem;

// Every subcommand's flags, as farlab-headless has them: the walk finds a new flag by itself.
struct Program {
  CLI::App app;
  headless::CommandRun run;
  Program() { headless::build_program(app, run); }
};

// What a flag's value is, by the type it shows in --help: add_number_flag's INT and NUMBER, and
// CLI11's own names, so that a numeric flag added without add_number_flag is walked too.
enum class Kind { Integer, Real, Text };

Kind kind_of(const CLI::Option& o) {
  const std::string type = o.get_type_name();
  const std::string first = type.substr(0, type.find_first_of(" :"));
  if (first == "INT" || first == "UINT") return Kind::Integer;
  if (first == "FLOAT" || first == "NUMBER") return Kind::Real;
  return Kind::Text;
}

// Values no numeric flag can mean: negative, beyond any type, not a number, NaN, infinite,
// empty; for integers also fractional. (No flag accepts a negative number.)
const std::vector<std::string> kBadIntegers = {"-1", "1.5", "99999999999999999999999", "abc", "", "nan"};
const std::vector<std::string> kBadReals = {"-1", "1e999", "nan", "inf", "-inf", "abc", ""};

// Flags whose value is made of numbers, each with values they must refuse.
const std::map<std::string, std::vector<std::string>> kCompound = {
    {"generate --size", {"-4x4", "4x-4", "4.5x4", "99999999999999999999x4", "4xabc", "1x4", "4x65", "4", ""}},
    {"train --set",
     {"learning_rate=-1", "learning_rate=1.5", "learning_rate=1e999", "learning_rate=nan", "learning_rate=abc",
      "learning_rate=", "episodes=-5", "episodes=1.5", "episodes=99999999999999999999", "episodes=0"}},
    {"experiment --budget",
     {"oracle=-5", "oracle=1.5", "oracle=99999999999999999999", "oracle=abc", "oracle=", "oracle=0", "oracle=-5s",
      "oracle=nans", "oracle=1e999s"}},
    {"experiment --seeds", {"-3", "1.5", "99999999999999999999", "abc", "", "0", "3-1", "1--2"}},
    {"learning-speed --budget", {"qlearning=-5", "qlearning=1.5", "qlearning=abc", "qlearning=", "qlearning=0"}},
    {"learning-speed --seeds", {"-3", "1.5", "abc", "", "0", "3-1"}},
    {"import --params", {R"({"CE": -1})", R"({"CE": 1e999})", R"({"CE": "abc"})", R"({"max_steps": 1.5})"}},
};

// Flags whose values are words (files, names, choices): nothing numeric to check. A flag that
// is on no list fails the walk, so that a new one is looked at.
const std::set<std::string> kWords = {
    "generate --preset",
    "generate --shape",
    "generate --name",
    "generate --output",
    "generate --wind-to",
    "train --scenario",
    "train --planner",
    "train --preset",
    "train --out",
    "evaluate --trajectory",
    "demo --out",
    "render --scenario",
    "render --trajectory",
    "render --overlay",
    "render --planner-state",
    "render --output",
    "video --trajectory",
    "video --output",
    "plot --curves",
    "plot --results",
    "plot --output",
    "experiment --presets",
    "experiment --scenarios",
    "experiment --planners",
    "learning-speed --planners",
    "learning-speed --preset-of",
    "learning-speed --field",
    "learning-speed --out",
    "train-generalist --out",
    "experiment --preset-of",
    "experiment --out",
    "experiment --report",
    "experiment --fires",
    "experiment --wind-to",
    "import map",
    "import --output",
    "import --name",
    "export scenario",
    "export --output",
    "forecast --scenario",
    "forecast --trajectory",
    "forecast --output",
    "front --scenario",
    "front --trajectory",
    "front --output",
};

class NumericFlags : public ::testing::Test {
 protected:
  // The files the command lines below read, made once: a small field, an oracle's run on it, and
  // the same with spreading fire.
  static void SetUpTestSuite() {
    inputs_ = new fs::path(fs::temp_directory_path() / ("farlab-numeric-flags-" + std::to_string(::getpid())));
    fs::remove_all(*inputs_);
    fs::create_directories(*inputs_ / "fields");
    for (const std::string& args :
         {"generate --size 4x4 --pois 2 --fires 1 --seed 1 -o " + input("fields/f.json"),
          "train --scenario " + input("fields/f.json") + " --planner oracle --out " + input("run"),
          "generate --size 4x4 --pois 2 --fires 1 --seed 1 --dynamic -o " + input("fire.json"),
          "train --scenario " + input("fire.json") + " --planner oracle --out " + input("fire-run")}) {
      const auto made = testing::run_headless(args, input("stderr"));
      ASSERT_EQ(made.status, 0) << args << "\n" << made.err;
    }
    std::ofstream(input("m.txt")) << "....\n.B..\n..P.\n....\n";
  }
  static void TearDownTestSuite() {
    fs::remove_all(*inputs_);
    delete inputs_;
  }
  static std::string input(const std::string& name) { return (*inputs_ / name).string(); }

  // A command line of each subcommand that works and writes into out/ (evaluate prints), so
  // that a bad value taken would show.
  static std::string command_line(const std::string& subcommand) {
    const std::string out = input("out");
    const std::map<std::string, std::string> lines = {
        {"generate", "generate --size 4x4 --pois 2 -o " + out + "/f.json"},
        {"train",
         "train --scenario " + input("fields/f.json") + " --planner qlearning --set episodes=10 --out " + out + "/run"},
        {"evaluate", "evaluate --trajectory " + input("run/trajectory.json")},
        {"demo", "demo --out " + out + "/demo"},
        {"render", "render --trajectory " + input("run/trajectory.json") + " -o " + out + "/p.png"},
        {"video", "video --trajectory " + input("run/trajectory.json") + " -o " + out + "/frames/"},
        {"plot", "plot --curves " + input("run/curves.csv") + " -o " + out + "/c.png"},
        {"experiment",
         "experiment --scenarios " + input("fields") + " --planners oracle --seeds 1 --out " + out + "/e"},
        {"learning-speed",
         "learning-speed --planners qlearning --preset-of qlearning=tuned-no-polish --field forest8 "
         "--pois 4 --seeds 1 --out " +
             out + "/speed.json"},
        {"train-generalist", "train-generalist --fields 2 --epochs 1 --out " + out + "/model.json"},
        {"import", "import " + input("m.txt") + " -o " + out + "/s.json"},
        {"forecast", "forecast --trajectory " + input("fire-run/trajectory.json") + " --members 10 --ticks 3 -o " +
                         out + "/forecast.json"},
    };
    const auto it = lines.find(subcommand);
    return it == lines.end() ? "" : it->second;
  }

  // Runs `subcommand`'s working command line with `flag value` added: it must be refused with
  // exit 2 and one line naming the flag, and nothing written.
  static void expect_refused(const std::string& subcommand, const std::string& flag, const std::string& value) {
    const std::string line = command_line(subcommand);
    ASSERT_FALSE(line.empty()) << subcommand << " has numeric flags: give it a command line in command_line()";
    fs::remove_all(input("out"));
    fs::create_directories(input("out"));
    const std::string args = line + " " + flag + " '" + value + "'";
    const auto r = testing::run_headless(args, input("stderr"));
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    const std::string named = "farlab-headless: " + flag;
    EXPECT_TRUE(r.err.starts_with(named + ":") || r.err.starts_with(named + " ")) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_TRUE(fs::is_empty(input("out"))) << args;
  }

  static fs::path* inputs_;
};

fs::path* NumericFlags::inputs_ = nullptr;

TEST_F(NumericFlags, EveryNumericFlagRefusesWhatItCannotMean) {
  Program program;
  std::size_t walked = 0;
  for (const CLI::App* sub : program.app.get_subcommands({})) {
    for (const CLI::Option* o : sub->get_options()) {
      if (o->get_items_expected_max() == 0) continue;  // a flag without a value: --dynamic, --help
      const std::string flag = o->get_name(), key = sub->get_name() + " " + flag;
      SCOPED_TRACE(key + " " + o->get_type_name());
      const Kind kind = kind_of(*o);
      if (kind == Kind::Text) {
        EXPECT_TRUE(kWords.contains(key) || kCompound.contains(key))
            << "a new flag: if its value holds numbers, give them add_number_flag or list it in kCompound with values "
               "it must refuse; else list it in kWords";
        continue;
      }
      for (const std::string& value : kind == Kind::Integer ? kBadIntegers : kBadReals)
        expect_refused(sub->get_name(), flag, value);
      ++walked;
    }
  }
  EXPECT_GE(walked, 28u);  // as many as there are today: the walk found them
}

TEST_F(NumericFlags, NumbersInsideAValueAreRefusedAlike) {
  for (const auto& [key, values] : kCompound) {
    const std::string subcommand = key.substr(0, key.find(' ')), flag = key.substr(key.find(' ') + 1);
    for (const std::string& value : values) {
      SCOPED_TRACE(key + " " + value);
      expect_refused(subcommand, flag, value);
    }
  }
}

TEST_F(NumericFlags, TheLineSaysWhatTheFlagAccepts) {
  const struct {
    std::string args, says;
  } refused[] = {
      {"generate --size 4x4 --pois 2 --seed -1", "--seed: must be an integer from 0 to 2^64-1"},
      {"generate --size 4x4 --pois 2 --fire-seed -2", "--fire-seed: must be an integer from 0 to 2^64-1"},
      {"generate --size 4x4 --pois 300", "--pois: must be an integer from 0 to 256"},
      {"generate --size 1x4 --pois 2", "--size 1x4: the width must be an integer from 2 to 64"},
      {"generate --size 4x4 --pois 2 --p-burn nan", "--p-burn: must be a number from 0 to 1"},
      {"generate --size 4x4 --pois 2 --wind-speed inf", "--wind-speed: must be a finite number, 0 or more"},
      {"train --episodes -5", "--episodes: must be an integer from 1 to 2^31-1"},
      {"train --seconds 0", "--seconds: must be a finite number greater than 0"},
      {"train --set learning_rate=2 --describe", "--set learning_rate: must be a number from 0 to 1"},
      {"video --trajectory t.json --fps 1000 -o v.mp4", "--fps: must be a number from 0.1 to 240"},
      {"experiment --pois 16,8.5", "--pois: must be an integer from 0 to 256"},
  };
  for (const auto& r : refused) {
    const auto ran = testing::run_headless(r.args, input("stderr"));
    EXPECT_EQ(ran.status, 2) << r.args;
    EXPECT_EQ(ran.err, "farlab-headless: " + r.says + "\n") << r.args;
  }
}

TEST_F(NumericFlags, GoodNumbersStillPass) {
  // Leading zeros are decimal (CLI11 alone read 010 as octal 8), and -0 is 0.
  const auto r = testing::run_headless(
      "generate --size 04x4 --pois 02 --seed 010 --fire-seed 18446744073709551615 --p-burn -0 --wind-speed 1e1",
      input("stderr"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"name\": \"random-4x4-2-0-0-s10\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"seed\": 18446744073709551615"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"p_burn\": 0.0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"wind_speed\": 10.0"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace farlab
