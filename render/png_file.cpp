#include "render/png_file.h"

// Declarations only: Debian's libstb already holds the implementation.
#include <stb_image_write.h>

#include <stdexcept>

#include "sim/atomic_write.h"

namespace farlab::render {

namespace {

void append(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

std::string encode_png(const Image& image) {
  // RGB: a quarter less to compress than RGBA, and the alpha channel is always opaque.
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image.width) * image.height * 3);
  for (std::size_t i = 0, j = 0; j < rgb.size(); i += 4, j += 3) {
    rgb[j] = image.rgba[i];
    rgb[j + 1] = image.rgba[i + 1];
    rgb[j + 2] = image.rgba[i + 2];
  }
  // Figures are flat colour: with no row filter stb's deflate runs twice as fast as with its
  // per-row filter search, and the files come out smaller (measured by render_bench). The
  // settings are libstb globals: set for this call only.
  const int level = stbi_write_png_compression_level, filter = stbi_write_force_png_filter;
  stbi_write_png_compression_level = 4;
  stbi_write_force_png_filter = 0;
  std::string out;
  const int ok = stbi_write_png_to_func(append, &out, image.width, image.height, 3, rgb.data(), image.width * 3);
  stbi_write_png_compression_level = level;
  stbi_write_force_png_filter = filter;
  if (!ok) throw std::runtime_error("cannot encode a PNG image");
  return out;
}

void write_png_file(const std::filesystem::path& path, const Image& image) {
  write_file_atomically(path, encode_png(image));
}

}  // namespace farlab::render
