#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "headless/command.h"
#include "headless/unknown_name.h"
#include "tests/headless/run_program.h"

namespace farlab {
namespace {

namespace fs = std::filesystem;

// What unknown_name_message says of farlab-headless's command line `words`, parsed in this
// process by the program's own subcommands.
std::optional<std::string> message_for(const std::vector<std::string>& words) {
  CLI::App app;
  headless::CommandRun run;
  headless::build_program(app, run);
  std::vector<const char*> argv = {"farlab-headless"};
  for (const std::string& w : words) argv.push_back(w.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {
    return headless::unknown_name_message(app);
  }
  return std::nullopt;
}

// `name` with its first two letters after the dashes swapped, a typo one edit away.
std::string swapped(std::string name) {
  const std::size_t at = name.find_first_not_of('-');
  std::swap(name[at], name[at + 1]);
  return name;
}

TEST(UnknownName, EveryFlagMistypedSuggestsItself) {
  CLI::App app;
  headless::CommandRun run;
  headless::build_program(app, run);
  std::size_t tried = 0;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_prefix_command()) continue;  // bench: its words are Google Benchmark's
    for (const CLI::Option* o : sub->get_options())
      for (const std::string& long_name : o->get_lnames()) {
        const std::string flag = "--" + long_name, typo = swapped(flag);
        if (long_name.size() < 4 || typo == flag) continue;
        EXPECT_EQ(message_for({sub->get_name(), typo}),
                  typo + ": " + sub->get_name() + " has no such flag; did you mean " + flag + "?");
        ++tried;
      }
  }
  EXPECT_GE(tried, 60u);
}

TEST(UnknownName, EverySubcommandMistypedSuggestsItself) {
  CLI::App app;
  headless::CommandRun run;
  headless::build_program(app, run);
  for (const CLI::App* sub : app.get_subcommands({})) {
    const std::string typo = sub->get_name().substr(0, sub->get_name().size() - 1);
    EXPECT_EQ(message_for({typo}), typo + ": no such subcommand; did you mean " + sub->get_name() + "?");
  }
}

TEST(UnknownName, ManyKindsOfMistake) {
  const struct {
    std::vector<std::string> words;
    std::optional<std::string> says;
  } cases[] = {
      {{"train", "--scenaro", "f.json"}, "--scenaro: train has no such flag; did you mean --scenario?"},
      {{"train", "--epsiodes=5"}, "--epsiodes: train has no such flag; did you mean --episodes?"},
      {{"train", "-scenario", "f.json"}, "-scenario: train has no such flag; did you mean --scenario?"},
      // train writes --out, the others -o or --output.
      {{"generate", "--preset", "forest8", "--out", "f.json"},
       "--out: generate has no such flag; did you mean --output?"},
      {{"train", "--output", "run"}, "--output: train has no such flag; did you mean --out?"},
      {{"experiment", "--seed", "3"}, "--seed: experiment has no such flag; did you mean --seeds?"},
      // Named before the missing --output that may follow from it.
      {{"video", "--trajectory", "t.json", "--outptu", "v.mp4"},
       "--outptu: video has no such flag; did you mean --output?"},
      // Nothing near: no guess, the help to read.
      {{"render", "--x", "1"}, "--x: render has no such flag (see farlab-headless render --help)"},
      {{"train", "--frobnicate"}, "--frobnicate: train has no such flag (see farlab-headless train --help)"},
      {{"frobnicate"}, "frobnicate: no such subcommand (see farlab-headless --help)"},
      {{"genrate", "--preset", "forest8"}, "genrate: no such subcommand; did you mean generate?"},
      {{"--verison"}, "--verison: farlab-headless has no such flag; did you mean --version?"},
      {{"generate", "--preset", "forest8", "extra"},
       "extra: unexpected argument (see farlab-headless generate --help)"},
      // Every word known: the refusal is of something else.
      {{"video", "--trajectory", "t.json"}, std::nullopt},
      {{}, std::nullopt},
      {{"bench", "--benchmark_nonsense"}, std::nullopt},
  };
  for (const auto& c : cases) {
    std::string line;
    for (const std::string& w : c.words) line += w + " ";
    EXPECT_EQ(message_for(c.words), c.says) << line;
  }
}

// Through the program: exit 2, the one line, nothing written.
TEST(UnknownName, TheProgramSaysItInOneLine) {
  const fs::path dir = fs::temp_directory_path() / ("farlab-unknown-name-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string err = (dir / "stderr").string(), field = (dir / "f.json").string();
  const auto typo = testing::run_headless("generate --preset forest8 --sede 3 -o " + field, err);
  EXPECT_EQ(typo.status, 2);
  EXPECT_EQ(typo.err, "farlab-headless: --sede: generate has no such flag; did you mean --seed?\n");
  const auto subcommand = testing::run_headless("generat --preset forest8 -o " + field, err);
  EXPECT_EQ(subcommand.status, 2);
  EXPECT_EQ(subcommand.err, "farlab-headless: generat: no such subcommand; did you mean generate?\n");
  EXPECT_FALSE(fs::exists(field));
  // Other refusals keep CLI11's line and the pointer to --help.
  const auto missing = testing::run_headless("video --trajectory t.json", err);
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "farlab-headless: --output is required (see --help)\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace farlab
