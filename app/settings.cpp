#include "app/settings.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <pwd.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

#include "sim/atomic_write.h"
#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/json_writer.h"
#include "sim/printable.h"

namespace farlab::app {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kFormat = "farlab-settings/1";
constexpr int kMaxWindowSide = 16384;
constexpr std::array<std::string_view, 3> kOverlays = {"none", "policy", "value"};

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

// Reads one member if present; a bad value costs that key only, and its problem joins `problems`.
template <class Read>
void read_member(const JsonField& document, std::string_view key, std::vector<std::string>& problems, Read read) {
  const std::optional<JsonField> member = document.optional_member(key);
  if (!member) return;
  try {
    read(*member);
  } catch (const FileError& e) {
    problems.push_back(fmt::format("{}: {}", e.field, e.problem));
  }
}

int window_side(const JsonField& member) {
  const int side = member.as_int();
  if (side < 1 || side > kMaxWindowSide)
    member.fail(fmt::format("must be an integer from 1 to {}, got {}", kMaxWindowSide, side));
  return side;
}

// Entries that are not strings are skipped one by one; duplicates and entries past the cap, which only a hand edit
// can give, are dropped silently.
std::vector<std::string> recent_files(const JsonField& member, std::vector<std::string>& problems) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < member.array_size() && out.size() < Settings::kMaxRecentFiles; ++i) {
    try {
      std::string file = member.element(i).as_string();
      if (std::find(out.begin(), out.end(), file) == out.end()) out.push_back(std::move(file));
    } catch (const FileError& e) {
      problems.push_back(fmt::format("{}: {}", e.field, e.problem));
    }
  }
  return out;
}

Settings read_settings(const JsonField& document, std::vector<std::string>& problems) {
  Settings s;
  const auto string_member = [&](std::string_view key, std::string& to) {
    read_member(document, key, problems, [&](const JsonField& m) { to = m.as_string(); });
  };
  read_member(document, "recent_files", problems,
              [&](const JsonField& m) { s.recent_files = recent_files(m, problems); });
  string_member("last_directory", s.last_directory);
  string_member("tool", s.tool);
  read_member(document, "window_width", problems, [&](const JsonField& m) { s.window_width = window_side(m); });
  read_member(document, "window_height", problems, [&](const JsonField& m) { s.window_height = window_side(m); });
  string_member("planner", s.planner);
  string_member("planner_preset", s.planner_preset);
  read_member(document, "overlay", problems, [&](const JsonField& m) {
    std::string overlay = m.as_string();
    if (std::find(kOverlays.begin(), kOverlays.end(), overlay) == kOverlays.end())
      m.fail(fmt::format("must be \"none\", \"policy\" or \"value\", got {}", json_quoted(overlay)));
    s.overlay = std::move(overlay);
  });
  read_member(document, "playback_speed", problems, [&](const JsonField& m) {
    const double speed = m.as_number();
    if (speed <= 0) m.fail(fmt::format("must be greater than 0, got {}", speed));
    s.playback_speed = speed;
  });
  read_member(document, "keep_training", problems, [&](const JsonField& m) { s.keep_training = m.as_bool(); });
  string_member("layout", s.layout);
  return s;
}

}  // namespace

void Settings::add_recent(const std::string& path) {
  if (path.empty()) return;
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) absolute = path;  // no working directory: the path as given beats losing it
  std::string normal = absolute.lexically_normal().string();
  std::erase(recent_files, normal);
  recent_files.insert(recent_files.begin(), std::move(normal));
  if (recent_files.size() > kMaxRecentFiles) recent_files.resize(kMaxRecentFiles);
}

fs::path settings_path() {
  if (std::string file = environment("FARLAB_SETTINGS"); !file.empty()) return file;
  const fs::path file = fs::path("farlab") / "settings.json";
  if (const fs::path config = environment("XDG_CONFIG_HOME"); config.is_absolute()) return config / file;
  std::string home = environment("HOME");
  if (home.empty())
    if (const passwd* user = ::getpwuid(::getuid()); user && user->pw_dir) home = user->pw_dir;
  if (home.empty()) return {};
  return fs::path(home) / ".config" / file;
}

Settings load_settings(const fs::path& path, std::string* warning) {
  if (warning) warning->clear();
  std::error_code ec;
  if (fs::status(path, ec).type() == fs::file_type::not_found) return {};
  const std::string source = path.string();
  try {
    const nlohmann::json document = parse_json_text(read_file_bytes(path), source);
    const JsonField root(document, source);
    root.require_format(kFormat);
    std::vector<std::string> problems;
    Settings settings = read_settings(root, problems);
    // The parts of a FileError are as the file gave them: escaped here, as FileError::what() is.
    if (warning && !problems.empty()) *warning = printable(fmt::format("{}: {}", source, fmt::join(problems, "; ")));
    return settings;
  } catch (const FileError& e) {
    if (warning) *warning = e.what();
    return {};
  }
}

void save_settings(const fs::path& path, const Settings& s) {
  if (path.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec)
      throw FileError(path.string(), "",
                      fmt::format("cannot create the folder {}: {}", path.parent_path().string(), ec.message()));
  }
  nlohmann::ordered_json document;
  document["format"] = std::string(kFormat);
  document["recent_files"] = s.recent_files;
  document["last_directory"] = s.last_directory;
  document["tool"] = s.tool;
  document["window_width"] = s.window_width;
  document["window_height"] = s.window_height;
  document["planner"] = s.planner;
  document["planner_preset"] = s.planner_preset;
  document["overlay"] = s.overlay;
  document["playback_speed"] = s.playback_speed;
  document["keep_training"] = s.keep_training;
  // Last: the longest value, and the one a reader of the file cares least about.
  document["layout"] = s.layout;
  write_file_atomically(path, to_file_text(document));
}

}  // namespace farlab::app
