#pragma once

#include <filesystem>
#include <string_view>

namespace farlab {

// Writes `contents` to `path` through a temporary file in the same folder renamed into place,
// so readers see the old file or the complete new one, never a part. Throws std::system_error
// ("PATH: cannot write: REASON") on failure, leaving no temporary file behind.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace farlab
