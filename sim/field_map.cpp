#include "sim/field_map.h"

#include <fmt/format.h>

#include "sim/file_error.h"

namespace farlab {

std::string map_location(MapFormat format, Cell c) {
  if (format == MapFormat::Png) return fmt::format("pixel row {}, column {}", c.y, c.x);
  return fmt::format("line {}, column {}", c.y + 1, c.x + 1);
}

FieldMap scenario_map(const Scenario& s) {
  FieldMap map{s.width, s.height, std::vector<MapCell>(static_cast<std::size_t>(s.width) * s.height, MapCell::Free)};
  const auto paint = [&](const std::vector<Cell>& cells, MapCell kind) {
    for (Cell c : cells) map.cells[static_cast<std::size_t>(c.y) * s.width + c.x] = kind;
  };
  paint(s.fires, MapCell::Fire);
  paint(s.obstacles, MapCell::Obstacle);
  paint(s.pois, MapCell::Poi);
  paint(s.no_fly, MapCell::NoFly);
  paint({s.base}, MapCell::Base);
  return map;
}

Scenario map_scenario(const FieldMap& map, MapFormat format, std::string_view source, std::string name) {
  const std::string file(source);
  for (auto [side, what] : {std::pair{map.height, "row"}, {map.width, "column"}})
    if (side < kMinFieldSide || side > kMaxFieldSide)
      throw FileError(file, "",
                      fmt::format("the map has {} {}{}, a field has {}..{}", side, what, side == 1 ? "" : "s",
                                  kMinFieldSide, kMaxFieldSide));
  Scenario s;
  s.name = std::move(name);
  s.width = map.width;
  s.height = map.height;
  s.params = {};
  bool has_base = false;
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const Cell c{x, y};
      switch (map.at(c)) {
        case MapCell::Free: break;
        case MapCell::Fire: s.fires.push_back(c); break;
        case MapCell::Obstacle: s.obstacles.push_back(c); break;
        case MapCell::NoFly: s.no_fly.push_back(c); break;
        case MapCell::Poi:
          if (s.pois.size() == static_cast<std::size_t>(kMaxPois))
            throw FileError(file, map_location(format, c),
                            fmt::format("PoI number {}, more than the {} supported", kMaxPois + 1, kMaxPois));
          s.pois.push_back(c);
          break;
        case MapCell::Base:
          if (has_base)
            throw FileError(file, map_location(format, c),
                            fmt::format("a second base (the first is at {})", map_location(format, s.base)));
          s.base = c;
          has_base = true;
          break;
      }
    }
  if (!has_base)
    throw FileError(
        file, "",
        format == MapFormat::Text ? "the map has no base (B)" : "the map has no base (a green pixel, RGB 0 255 0)");
  return s;
}

}  // namespace farlab
