#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/directory_listing.h"

namespace farlab::app {

// A modal file browser in ImGui: folders to walk, files of the wanted kinds, a name to type.
class FileDialog {
 public:
  enum class Mode { Open, Save };

  void open(Mode mode, std::string title, std::filesystem::path folder, std::string file_name,
            std::vector<std::string> extensions);
  bool is_open() const { return open_; }
  // Draws the dialog while it is open; returns the chosen path on the frame it is chosen.
  std::optional<std::filesystem::path> draw();

 private:
  void enter(std::filesystem::path folder);

  bool open_ = false;
  bool opened_this_frame_ = false;
  Mode mode_ = Mode::Open;
  std::string title_;
  std::filesystem::path folder_;
  std::string folder_text_;
  std::string name_;
  std::vector<std::string> extensions_;
  std::vector<DirectoryEntry> entries_;
  std::string error_;
};

}  // namespace farlab::app
