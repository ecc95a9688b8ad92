#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "sim/field_map.h"

namespace farlab {

// The colour of a cell in a PNG map as 0xRRGGBB (SPEC section 8).
std::uint32_t map_colour(MapCell cell);
// The cell a colour stands for, or nothing for any other colour.
std::optional<MapCell> map_cell_of_colour(std::uint32_t rgb);

// Reads a map from RGBA pixels, one per cell, rows top to bottom. Throws FileError (file
// `source`) naming the pixel row and column of an unknown colour or a pixel that is not opaque,
// or an image over 64 x 64.
FieldMap map_of_pixels(int width, int height, std::span<const std::uint8_t> rgba, std::string_view source);
// Throws FileError naming `source` when an image of width x height pixels is too large to be a map.
void check_map_image_size(long width, long height, std::string_view source);

// The map as opaque RGBA pixels, one per cell.
std::vector<std::uint8_t> map_pixels(const FieldMap& map);

}  // namespace farlab
