#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scenario.h"

namespace farlab {

// What one cell of a map holds (SPEC section 8).
enum class MapCell : std::uint8_t { Free, Fire, Obstacle, Poi, Base, NoFly };
inline constexpr std::array<MapCell, 6> kAllMapCells = {MapCell::Free, MapCell::Fire, MapCell::Obstacle,
                                                        MapCell::Poi,  MapCell::Base, MapCell::NoFly};

// A field as a map draws it: one MapCell per cell, rows top to bottom.
struct FieldMap {
  int width = 0;
  int height = 0;
  std::vector<MapCell> cells;  // row-major, width * height

  MapCell at(Cell c) const { return cells[static_cast<std::size_t>(c.y) * width + c.x]; }
  friend bool operator==(const FieldMap&, const FieldMap&) = default;
};

// How a map file names a cell in messages: a text line and column, or a pixel.
enum class MapFormat { Text, Png };

// "line 3, column 5" (counted from 1, as editors do) or "pixel row 2, column 4" (from 0, as
// image editors and cell coordinates do) for the cell (4, 2).
std::string map_location(MapFormat format, Cell cell);

// The map of a valid scenario.
FieldMap scenario_map(const Scenario& scenario);

// The scenario a map draws, named `name`, with default params; cells of each kind listed in
// row-major order. Throws FileError (file `source`, field the cell's map_location) for a map
// with no base, two bases, more PoIs than supported, or sides outside 2..64.
Scenario map_scenario(const FieldMap& map, MapFormat format, std::string_view source, std::string name);

}  // namespace farlab
