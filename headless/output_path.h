#pragma once

#include <filesystem>
#include <string_view>

namespace farlab::headless {

// Checks before any work that an output path can be written: its folder exists and it is not
// a folder itself. A bad path is bad usage (exit 2), found before a long run, not after it.
void check_output_path(std::string_view flag, const std::filesystem::path& path);

}  // namespace farlab::headless
