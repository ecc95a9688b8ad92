#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace farlab::app {

// What the window remembers between runs, kept apart from its transient state.
struct Settings {
  static constexpr std::size_t kMaxRecentFiles = 10;

  std::vector<std::string> recent_files;  // scenario/trajectory files, most recent first, no duplicates
  std::string last_directory;
  std::string tool = "fire";  // the editor tool last used
  int window_width = 1280, window_height = 800;
  std::string layout;                                 // ImGui's ini text (window layout), stored verbatim
  std::string planner = "qlearning", planner_preset;  // last chosen
  std::string overlay = "none";                       // none|policy|value
  double playback_speed = 4;
  bool keep_training = false;  // an edit while a planner trains goes on training on the edited field

  // Puts `path`, made absolute and normalized, first in recent_files, dropping its older entry and any beyond
  // kMaxRecentFiles. An empty path is ignored.
  void add_recent(const std::string& path);

  friend bool operator==(const Settings&, const Settings&) = default;
};

// $FARLAB_SETTINGS if set, else $XDG_CONFIG_HOME/farlab/settings.json, else $HOME/.config/farlab/settings.json
// (HOME from the password database when unset); empty if none of these is known. Empty values, and a relative
// XDG_CONFIG_HOME (the XDG spec says to ignore it), count as unset.
std::filesystem::path settings_path();

// Missing file: defaults. Unreadable or corrupt file: defaults, and `warning` (if given) says what was wrong (file
// and problem). Unknown keys are ignored (a newer farlab may add some); a key of the wrong type or out of range
// keeps its default and is named in `warning`. `warning` is cleared when there is nothing to say.
Settings load_settings(const std::filesystem::path& path, std::string* warning = nullptr);

// Writes `settings` to `path` atomically, creating its folder if needed. Throws FileError or std::runtime_error
// naming the path on failure.
void save_settings(const std::filesystem::path& path, const Settings& settings);

}  // namespace farlab::app
