#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace farlab::app {

// One row of the Open/Save file browser.
struct DirectoryEntry {
  std::string name;
  bool directory = false;

  friend bool operator==(const DirectoryEntry&, const DirectoryEntry&) = default;
};

// The rows of the file browser for `folder`: folders first (".." first unless at the root), then regular files whose
// names end in one of `extensions` (e.g. {".json"}, compared ignoring ASCII case; empty: all files), each group
// sorted ignoring case. Hidden entries (leading '.') are left out; symbolic links count as what they point to, and
// broken ones are left out. Unreadable folder: an empty list, and `error` (if given) says why; otherwise `error`
// is cleared.
std::vector<DirectoryEntry> list_directory(const std::filesystem::path& folder, std::span<const std::string> extensions,
                                           std::string* error = nullptr);

}  // namespace farlab::app
