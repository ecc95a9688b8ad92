#include "sim/map_pixels.h"

#include <fmt/format.h>

#include "sim/file_error.h"

namespace farlab {

std::uint32_t map_colour(MapCell cell) {
  switch (cell) {
    case MapCell::Free: return 0xFFFFFF;
    case MapCell::Fire: return 0xFF0000;
    case MapCell::Obstacle: return 0x000000;
    case MapCell::Poi: return 0x0000FF;
    case MapCell::Base: return 0x00FF00;
    case MapCell::NoFly: return 0x808080;
  }
  return 0xFFFFFF;
}

std::optional<MapCell> map_cell_of_colour(std::uint32_t rgb) {
  for (MapCell cell : kAllMapCells)
    if (map_colour(cell) == rgb) return cell;
  return std::nullopt;
}

void check_map_image_size(long width, long height, std::string_view source) {
  if (width > kMaxFieldSide || height > kMaxFieldSide)
    throw FileError(std::string(source), "",
                    fmt::format("the image is {} x {} pixels, a map has at most {} x {} (one pixel a cell)", width,
                                height, kMaxFieldSide, kMaxFieldSide));
}

FieldMap map_of_pixels(int width, int height, std::span<const std::uint8_t> rgba, std::string_view source) {
  const std::string file(source);
  check_map_image_size(width, height, source);
  FieldMap map{width, height, {}};
  map.cells.reserve(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
      const std::uint32_t rgb = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
      if (p[3] != 255)
        throw FileError(file, map_location(MapFormat::Png, {x, y}),
                        fmt::format("is not opaque (alpha {}); a map's pixels are", p[3]));
      const auto cell = map_cell_of_colour(rgb);
      if (!cell)
        throw FileError(file, map_location(MapFormat::Png, {x, y}),
                        fmt::format("unknown colour RGB {} {} {} (a cell is white, red, black, blue, green or grey "
                                    "128 128 128)",
                                    p[0], p[1], p[2]));
      map.cells.push_back(*cell);
    }
  return map;
}

std::vector<std::uint8_t> map_pixels(const FieldMap& map) {
  std::vector<std::uint8_t> rgba;
  rgba.reserve(map.cells.size() * 4);
  for (MapCell cell : map.cells) {
    const std::uint32_t rgb = map_colour(cell);
    rgba.insert(rgba.end(), {static_cast<std::uint8_t>(rgb >> 16), static_cast<std::uint8_t>(rgb >> 8),
                             static_cast<std::uint8_t>(rgb), 255});
  }
  return rgba;
}

}  // namespace farlab
