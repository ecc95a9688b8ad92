#include "render/png_chunks.h"

#include <fmt/format.h>

#include <cstdint>

#include "sim/file_error.h"

namespace farlab::render {

namespace {

constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
constexpr std::size_t kChunkFrame = 12;  // length, type and CRC around a chunk's data

std::uint32_t big_endian(std::string_view bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

}  // namespace

std::optional<PngSize> declared_png_size(std::string_view bytes, std::string_view source) {
  if (!bytes.starts_with(kSignature)) return std::nullopt;
  std::optional<PngSize> size;
  for (std::size_t at = kSignature.size(); at + 8 <= bytes.size();) {
    const std::uint32_t length = big_endian(bytes, at);
    const std::string_view type = bytes.substr(at + 4, 4);
    if (length > bytes.size() - at || bytes.size() - at - length < kChunkFrame)
      throw FileError(std::string(source), "",
                      fmt::format("not a PNG image (the chunk at byte {} declares {} bytes, past the end of the file)",
                                  at, length));
    if (type == "IHDR" && length >= 8 && !size) size = PngSize{big_endian(bytes, at + 8), big_endian(bytes, at + 12)};
    if (type == "IEND") break;
    at += kChunkFrame + length;
  }
  return size;
}

}  // namespace farlab::render
