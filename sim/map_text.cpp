#include "sim/map_text.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>

#include "sim/file_error.h"

namespace farlab {

namespace {

std::optional<MapCell> cell_of_char(char c) {
  for (MapCell cell : kAllMapCells)
    if (map_char(cell) == c) return cell;
  return std::nullopt;
}

std::string shown(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte < 0x20 || byte >= 0x7f) return fmt::format("byte 0x{:02x}", byte);
  return fmt::format("'{}'", c);
}

}  // namespace

char map_char(MapCell cell) {
  switch (cell) {
    case MapCell::Free: return '.';
    case MapCell::Fire: return 'F';
    case MapCell::Obstacle: return '#';
    case MapCell::Poi: return 'P';
    case MapCell::Base: return 'B';
    case MapCell::NoFly: return 'X';
  }
  return '?';
}

FieldMap parse_map_text(std::string_view text, std::string_view source) {
  const std::string file(source);
  if (text.ends_with('\n')) text.remove_suffix(1);
  if (text.empty() || text == "\r") throw FileError(file, "", "file is empty");
  FieldMap map;
  int y = 0;
  for (std::size_t start = 0; start <= text.size(); ++y) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    if (line.ends_with('\r')) line.remove_suffix(1);
    if (y == kMaxFieldSide)
      throw FileError(file, fmt::format("line {}", y + 1),
                      fmt::format("the map has more than {} lines", kMaxFieldSide));
    const int width = static_cast<int>(std::min<std::size_t>(line.size(), kMaxFieldSide + 1));
    if (width > kMaxFieldSide)
      throw FileError(file, map_location(MapFormat::Text, {kMaxFieldSide, y}),
                      fmt::format("the line is longer than {} cells", kMaxFieldSide));
    if (y == 0) map.width = width;
    if (width != map.width)
      throw FileError(file, fmt::format("line {}", y + 1),
                      fmt::format("has {} cells, line 1 has {}", width, map.width));
    for (int x = 0; x < width; ++x) {
      const auto cell = cell_of_char(line[x]);
      if (!cell)
        throw FileError(file, map_location(MapFormat::Text, {x, y}),
                        fmt::format("unknown character {} (a cell is one of . F # P B X)", shown(line[x])));
      map.cells.push_back(*cell);
    }
  }
  map.height = y;
  return map;
}

std::string map_text(const FieldMap& map) {
  std::string out;
  out.reserve(static_cast<std::size_t>(map.width + 1) * map.height);
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) out += map_char(map.at({x, y}));
    out += '\n';
  }
  return out;
}

}  // namespace farlab
