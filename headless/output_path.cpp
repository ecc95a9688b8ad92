#include "headless/output_path.h"

#include <fmt/format.h>

#include "headless/command.h"

namespace farlab::headless {

void check_output_path(std::string_view flag, const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw UsageError(fmt::format("{} {}: folder {} does not exist", flag, path.string(), folder.string()));
  if (fs::is_directory(path, ec)) throw UsageError(fmt::format("{} {}: is a folder", flag, path.string()));
}

}  // namespace farlab::headless
