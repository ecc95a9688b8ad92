#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "sim/scenario.h"

namespace farlab::app {

// A shape the field's area can take (SPEC section 8): the cells outside it become no-fly.
enum class Stencil { Circle, L, Corridor };
inline constexpr Stencil kStencils[] = {Stencil::Circle, Stencil::L, Stencil::Corridor};
std::string_view to_string(Stencil stencil);

// Whether cell (x, y) of a width x height field lies inside the shape: Circle, the ellipse
// inscribed in the field (a cell by its centre); L, the left half of the columns and the lower
// half of the rows; Corridor, the middle third of the rows across the whole width.
bool inside_stencil(Stencil stencil, int width, int height, Cell cell);

// The scenario with exactly the cells outside the shape no-fly: what stood there is removed,
// cells inside are no longer no-fly. A base outside moves to the nearest free cell inside
// (ties in row-major order); nothing, when the shape has no free cell.
std::optional<Scenario> apply_stencil(const Scenario& scenario, Stencil stencil);

}  // namespace farlab::app
