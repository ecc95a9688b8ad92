#pragma once

#include <filesystem>
#include <string>

#include "render/image.h"

namespace farlab::render {

// The image as PNG file contents, without its alpha channel (figures are opaque).
std::string encode_png(const Image& image);

// Writes the image as a PNG file atomically (temporary file renamed into place); throws
// std::system_error on I/O failure.
void write_png_file(const std::filesystem::path& path, const Image& image);

}  // namespace farlab::render
