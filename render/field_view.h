#pragma once

#include <imgui.h>

#include "sim/cell.h"

namespace farlab::render {

// Where a field's cells are on screen: whole-pixel square cells from a top-left corner, so
// grid lines fall on pixels and a cell's pixels can be found exactly.
struct FieldView {
  ImVec2 origin;   // top-left corner of cell (0, 0)
  float cell = 0;  // side of one cell, in whole pixels
  int width = 0;   // columns
  int height = 0;  // rows

  ImVec2 corner(Cell c) const { return {origin.x + c.x * cell, origin.y + c.y * cell}; }
  ImVec2 centre(Cell c) const { return {origin.x + (c.x + 0.5f) * cell, origin.y + (c.y + 0.5f) * cell}; }
  // A point of a cell given as fractions of its side from its top-left corner.
  ImVec2 at(Cell c, float fx, float fy) const { return {origin.x + (c.x + fx) * cell, origin.y + (c.y + fy) * cell}; }
  ImVec2 max() const { return {origin.x + width * cell, origin.y + height * cell}; }
};

// The largest whole-pixel cells that fit a width x height field into [min, max], centred.
FieldView fit_field(ImVec2 min, ImVec2 max, int width, int height);

}  // namespace farlab::render
