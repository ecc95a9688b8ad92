#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "sim/cell.h"

namespace farlab {

// The text of a farlab file: 2-space indent, one member or nested entry per line, arrays of
// plain values (a cell [x, y], the actions) on one line, and a final newline.
std::string to_file_text(const nlohmann::ordered_json& document);

// A cell as files write it: [x, y].
nlohmann::ordered_json cell_to_json(Cell cell);
// A list of cells: [[x, y], ...].
nlohmann::ordered_json cells_to_json(std::span<const Cell> cells);

}  // namespace farlab
