#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace farlab::render {

// An RGBA image, 8 bits a channel, rows top to bottom.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  // The pixel as 0xRRGGBB.
  std::uint32_t rgb(int x, int y) const {
    const std::uint8_t* p = pixel(x, y);
    return (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
  }
};

}  // namespace farlab::render
