#pragma once

#include <string>
#include <string_view>

#include "sim/field_map.h"

namespace farlab {

// The character of a cell in a text map: . F # P B X (SPEC section 8).
char map_char(MapCell cell);

// Reads a text map: one line per row, one character per cell, a final line break optional
// (and "\r\n" read as one). Throws FileError (file `source`) naming the line and column of an
// unknown character, a line of another length than the first, a map over 64 lines or columns,
// or an empty file.
FieldMap parse_map_text(std::string_view text, std::string_view source);

// The map as text, each row ending in a line break.
std::string map_text(const FieldMap& map);

}  // namespace farlab
