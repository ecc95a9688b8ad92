#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace farlab::render {

// A PNG's size as its header declares it.
struct PngSize {
  long width = 0;
  long height = 0;
};

// stb_image trusts a chunk's declared length and the header's image size, and allocates for
// them before it reads: a few hundred corrupted bytes can ask for gigabytes (a fuzz finding,
// tests/fuzz/regressions/map_png). This walk over the chunks reads nothing but their lengths.
// Throws FileError naming `source` when a chunk runs past the end of the bytes; returns the
// header's size, or nothing for bytes that are not a PNG or hold no header (stb names those).
std::optional<PngSize> declared_png_size(std::string_view bytes, std::string_view source);

}  // namespace farlab::render
