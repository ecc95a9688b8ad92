#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "sim/field_map.h"

namespace farlab::render {

// Reads a PNG map, one pixel a cell (SPEC section 8); throws FileError (file `source`) for bytes
// that are not an image, and as map_of_pixels for bad pixels.
FieldMap decode_map_png(std::string_view bytes, std::string_view source);
// The map as PNG file contents, one pixel a cell.
std::string encode_map_png(const FieldMap& map);

// The format a map file's extension names: .txt text, .png PNG; std::invalid_argument otherwise.
MapFormat map_file_format(const std::filesystem::path& path);
// Reads a text or PNG map file as a scenario with default params, named `name` or, when that
// is empty, after the file; throws FileError naming the line and column or pixel of a bad cell.
Scenario read_map_file(const std::filesystem::path& path, std::string name = {});
// Writes the scenario's map atomically, text or PNG by the extension.
void write_map_file(const std::filesystem::path& path, const Scenario& scenario);

}  // namespace farlab::render
