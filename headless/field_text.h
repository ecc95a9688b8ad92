#pragma once

#include <span>
#include <string>

#include "sim/field.h"

namespace farlab::headless {

// The field as terminal text, one character per cell: B base, F fire, # obstacle, X no-fly, H/M/L a PoI
// by risk, * a cell of `path`, . free. With `color`, ANSI colours as in the paper's Figure 6.
std::string field_text(const Field& field, std::span<const Cell> path, bool color);

}  // namespace farlab::headless
