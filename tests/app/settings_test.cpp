#include "app/settings.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/file_error.h"
#include "tests/sim/temp_dir.h"

namespace farlab::app {
namespace {

namespace fs = std::filesystem;

using testing::read_text;
using testing::write_text;

class TempDir : public testing::TempDir {
 public:
  TempDir() : testing::TempDir("farlab-settings") {}
};

// Sets or unsets an environment variable for one test, restoring it afterwards.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = ::getenv(name)) old_ = old;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

Settings non_default_settings() {
  Settings s;
  s.recent_files = {"/data/fires/b.json", "/data/fires/a.json"};
  s.last_directory = "/data/fires";
  s.tool = "poi";
  s.window_width = 1920;
  s.window_height = 1080;
  s.layout = "[Window][Scene]\nPos=0,0\nSize=900,700\n\n[Docking][Data]\nDockSpace ID=0x8B93E3BD \"quoted\" \\ é\n";
  s.planner = "ddqn";
  s.planner_preset = "paper";
  s.overlay = "value";
  s.playback_speed = 12.5;
  s.keep_training = true;
  return s;
}

std::string settings_text(const std::string& members) {
  return R"({"format": "farlab-settings/1")" + (members.empty() ? "" : ", " + members) + "}";
}

TEST(Settings, Defaults) {
  const Settings s;
  EXPECT_TRUE(s.recent_files.empty());
  EXPECT_EQ(s.last_directory, "");
  EXPECT_EQ(s.tool, "fire");
  EXPECT_EQ(s.window_width, 1280);
  EXPECT_EQ(s.window_height, 800);
  EXPECT_EQ(s.layout, "");
  EXPECT_EQ(s.planner, "qlearning");
  EXPECT_EQ(s.planner_preset, "");
  EXPECT_EQ(s.overlay, "none");
  EXPECT_EQ(s.playback_speed, 4.0);
  EXPECT_FALSE(s.keep_training);
}

TEST(Settings, RoundTrip) {
  const TempDir dir;
  const fs::path path = dir.path() / "settings.json";
  const Settings saved = non_default_settings();
  save_settings(path, saved);
  std::string warning = "stale";
  EXPECT_EQ(load_settings(path, &warning), saved);
  EXPECT_EQ(warning, "");
  EXPECT_EQ(dir.names(), std::vector<std::string>{"settings.json"});  // no temporary left behind
  EXPECT_TRUE(read_text(path).starts_with("{\n  \"format\": \"farlab-settings/1\",\n")) << read_text(path);
}

TEST(Settings, RoundTripOfDefaults) {
  const TempDir dir;
  const fs::path path = dir.path() / "settings.json";
  save_settings(path, Settings{});
  EXPECT_EQ(load_settings(path), Settings{});
}

TEST(Settings, SaveCreatesTheFolderAndReplacesTheFile) {
  const TempDir dir;
  const fs::path path = dir.path() / "config" / "farlab" / "settings.json";
  save_settings(path, Settings{});
  Settings changed;
  changed.tool = "obstacle";
  save_settings(path, changed);
  EXPECT_EQ(load_settings(path).tool, "obstacle");
}

TEST(Settings, SaveFailureNamesThePath) {
  const TempDir dir;
  write_text(dir.path() / "file", "not a folder");
  const fs::path under_file = dir.path() / "file" / "settings.json";
  try {
    save_settings(under_file, Settings{});
    FAIL() << "saved under a file";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(under_file.string()), std::string::npos) << e.what();
  }
  // A folder where the file should be: the rename fails.
  fs::create_directory(dir.path() / "taken");
  try {
    save_settings(dir.path() / "taken", Settings{});
    FAIL() << "saved over a folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir.path() / "taken").string()), std::string::npos) << e.what();
  }
}

TEST(Settings, MissingFileGivesDefaultsQuietly) {
  const TempDir dir;
  std::string warning = "stale";
  EXPECT_EQ(load_settings(dir.path() / "absent.json", &warning), Settings{});
  EXPECT_EQ(warning, "");
  EXPECT_EQ(load_settings(dir.path() / "absent" / "settings.json", &warning), Settings{});
  EXPECT_EQ(warning, "");
}

TEST(Settings, CorruptFileGivesDefaultsAndAWarning) {
  const TempDir dir;
  const fs::path path = dir.path() / "settings.json";
  const auto warning_for = [&](const std::string& text) {
    write_text(path, text);
    std::string warning;
    EXPECT_EQ(load_settings(path, &warning), Settings{}) << text;
    EXPECT_TRUE(warning.starts_with(path.string() + ": ")) << warning;
    return warning;
  };
  EXPECT_NE(warning_for(R"({"format": "farlab-settings/1", "tool": )").find("not valid JSON"), std::string::npos);
  EXPECT_NE(warning_for("").find("file is empty"), std::string::npos);
  EXPECT_NE(warning_for("[1, 2]").find("must be an object"), std::string::npos);
  EXPECT_NE(warning_for(R"({"tool": "poi"})").find("format: is missing"), std::string::npos);
  EXPECT_NE(warning_for(R"({"format": "farlab-scenario/1", "tool": "poi"})").find("format: expected"),
            std::string::npos);
  EXPECT_NE(warning_for(settings_text(R"("tool": "poi", "tool": "fire")")).find("tool: is given more than once"),
            std::string::npos);
  // Without a place for the warning, still the defaults.
  write_text(path, "{");
  EXPECT_EQ(load_settings(path), Settings{});
}

TEST(Settings, FolderInsteadOfFileGivesAWarning) {
  const TempDir dir;
  std::string warning;
  EXPECT_EQ(load_settings(dir.path(), &warning), Settings{});
  EXPECT_NE(warning.find("cannot open"), std::string::npos) << warning;
}

TEST(Settings, UnknownKeysAreIgnored) {
  const TempDir dir;
  const fs::path path = dir.path() / "settings.json";
  write_text(path, settings_text(R"("tool": "poi", "theme": {"dark": true}, "window_width": 640)"));
  std::string warning;
  const Settings s = load_settings(path, &warning);
  EXPECT_EQ(warning, "");
  EXPECT_EQ(s.tool, "poi");
  EXPECT_EQ(s.window_width, 640);
  EXPECT_EQ(s.window_height, 800);
}

TEST(Settings, AnEmptyObjectGivesDefaults) {
  const TempDir dir;
  const fs::path path = dir.path() / "settings.json";
  write_text(path, settings_text(""));
  std::string warning;
  EXPECT_EQ(load_settings(path, &warning), Settings{});
  EXPECT_EQ(warning, "");
}

TEST(Settings, WrongTypesFallBackToEachKeysDefault) {
  const TempDir dir;
  const fs::path path = dir.path() / "settings.json";
  write_text(path, settings_text(R"("tool": "poi", "window_width": "wide", "window_height": 0,
    "overlay": "heat", "playback_speed": -1, "planner": 7, "planner_preset": "paper", "layout": null,
    "recent_files": ["/a.json", 3, "/a.json", "/b.json"], "last_directory": ["/tmp"])"));
  std::string warning;
  const Settings s = load_settings(path, &warning);
  EXPECT_EQ(s.tool, "poi");
  EXPECT_EQ(s.window_width, 1280);
  EXPECT_EQ(s.window_height, 800);
  EXPECT_EQ(s.overlay, "none");
  EXPECT_EQ(s.playback_speed, 4.0);
  EXPECT_EQ(s.planner, "qlearning");
  EXPECT_EQ(s.planner_preset, "paper");
  EXPECT_EQ(s.layout, "");
  EXPECT_EQ(s.recent_files, (std::vector<std::string>{"/a.json", "/b.json"}));
  EXPECT_EQ(s.last_directory, "");
  EXPECT_TRUE(warning.starts_with(path.string() + ": ")) << warning;
  for (const char* expected :
       {"window_width: must be an integer, got string", "window_height: must be an integer from 1 to 16384, got 0",
        R"(overlay: must be "none", "policy" or "value", got "heat")", "playback_speed: must be greater than 0",
        "planner: must be a string, got 7", "layout: must be a string, got null",
        "recent_files[1]: must be a string, got 3", "last_directory: must be a string, got array"})
    EXPECT_NE(warning.find(expected), std::string::npos) << expected << "\nnot in: " << warning;
  EXPECT_EQ(warning.find("tool"), std::string::npos) << warning;
}

TEST(Settings, RecentFilesNotAnArrayFallBack) {
  const TempDir dir;
  const fs::path path = dir.path() / "settings.json";
  write_text(path, settings_text(R"("recent_files": "/a.json")"));
  std::string warning;
  EXPECT_TRUE(load_settings(path, &warning).recent_files.empty());
  EXPECT_NE(warning.find("recent_files: must be an array, got string"), std::string::npos) << warning;
}

TEST(Settings, LoadKeepsAtMostTenRecentFiles) {
  const TempDir dir;
  const fs::path path = dir.path() / "settings.json";
  nlohmann::json document = {{"format", "farlab-settings/1"}, {"recent_files", nlohmann::json::array()}};
  for (int i = 0; i < 12; ++i) document["recent_files"].push_back("/f" + std::to_string(i) + ".json");
  write_text(path, document.dump());
  const Settings s = load_settings(path);
  ASSERT_EQ(s.recent_files.size(), Settings::kMaxRecentFiles);
  EXPECT_EQ(s.recent_files.front(), "/f0.json");
  EXPECT_EQ(s.recent_files.back(), "/f9.json");
}

TEST(Settings, AddRecentPutsThePathFirstOnce) {
  Settings s;
  s.add_recent("/data/a.json");
  s.add_recent("/data/b.json");
  s.add_recent("/data/c.json");
  EXPECT_EQ(s.recent_files, (std::vector<std::string>{"/data/c.json", "/data/b.json", "/data/a.json"}));
  s.add_recent("/data/a.json");
  EXPECT_EQ(s.recent_files, (std::vector<std::string>{"/data/a.json", "/data/c.json", "/data/b.json"}));
  s.add_recent("/data/x/../c.json");  // the same file, written otherwise
  EXPECT_EQ(s.recent_files, (std::vector<std::string>{"/data/c.json", "/data/a.json", "/data/b.json"}));
  s.add_recent("");
  EXPECT_EQ(s.recent_files.size(), 3u);
}

TEST(Settings, AddRecentKeepsTheTenNewest) {
  Settings s;
  for (int i = 0; i < 12; ++i) s.add_recent("/f" + std::to_string(i) + ".json");
  ASSERT_EQ(s.recent_files.size(), Settings::kMaxRecentFiles);
  EXPECT_EQ(s.recent_files.front(), "/f11.json");
  EXPECT_EQ(s.recent_files.back(), "/f2.json");
}

TEST(Settings, AddRecentMakesPathsAbsolute) {
  Settings s;
  s.add_recent("scenarios/./a.json");
  EXPECT_EQ(s.recent_files, std::vector<std::string>{(fs::current_path() / "scenarios" / "a.json").string()});
}

TEST(Settings, SettingsPathPrecedence) {
  const ScopedEnv home("HOME", "/home/pilot");
  {
    const ScopedEnv farlab("FARLAB_SETTINGS", "/tmp/mine.json");
    const ScopedEnv xdg("XDG_CONFIG_HOME", "/xdg");
    EXPECT_EQ(settings_path(), fs::path("/tmp/mine.json"));
  }
  const ScopedEnv farlab("FARLAB_SETTINGS", nullptr);
  {
    const ScopedEnv xdg("XDG_CONFIG_HOME", "/xdg");
    EXPECT_EQ(settings_path(), fs::path("/xdg/farlab/settings.json"));
  }
  {
    const ScopedEnv xdg("XDG_CONFIG_HOME", nullptr);
    EXPECT_EQ(settings_path(), fs::path("/home/pilot/.config/farlab/settings.json"));
  }
}

TEST(Settings, SettingsPathIgnoresEmptyAndRelativeValues) {
  const ScopedEnv home("HOME", "/home/pilot");
  const ScopedEnv farlab("FARLAB_SETTINGS", "");
  {
    const ScopedEnv xdg("XDG_CONFIG_HOME", "");
    EXPECT_EQ(settings_path(), fs::path("/home/pilot/.config/farlab/settings.json"));
  }
  {
    const ScopedEnv xdg("XDG_CONFIG_HOME", "relative/config");
    EXPECT_EQ(settings_path(), fs::path("/home/pilot/.config/farlab/settings.json"));
  }
}

TEST(Settings, SettingsPathWithoutHomeAsksThePasswordDatabase) {
  const ScopedEnv farlab("FARLAB_SETTINGS", nullptr);
  const ScopedEnv xdg("XDG_CONFIG_HOME", nullptr);
  const ScopedEnv home("HOME", nullptr);
  const fs::path path = settings_path();
  if (!path.empty()) {
    EXPECT_TRUE(path.is_absolute()) << path;
    EXPECT_EQ(path.filename(), "settings.json");
    EXPECT_EQ(path.parent_path().filename(), "farlab");
  }
}

}  // namespace
}  // namespace farlab::app
