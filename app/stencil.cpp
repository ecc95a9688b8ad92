#include "app/stencil.h"

#include <algorithm>
#include <array>
#include <limits>

#include "app/field_editor.h"

namespace farlab::app {

namespace {

constexpr std::array<std::string_view, std::size(kStencils)> kStencilNames = {"circle", "L", "corridor"};

}  // namespace

std::string_view to_string(Stencil stencil) { return kStencilNames[static_cast<std::size_t>(stencil)]; }

bool inside_stencil(Stencil stencil, int width, int height, Cell cell) {
  switch (stencil) {
    case Stencil::Circle: {
      const double rx = 0.5 * width, ry = 0.5 * height;
      const double dx = (cell.x + 0.5 - rx) / rx, dy = (cell.y + 0.5 - ry) / ry;
      return dx * dx + dy * dy <= 1.0;
    }
    case Stencil::L: return cell.x < (width + 1) / 2 || cell.y >= height / 2;
    case Stencil::Corridor: return cell.y >= height / 3 && cell.y < height - height / 3;
  }
  return true;
}

std::optional<Scenario> apply_stencil(const Scenario& scenario, Stencil stencil) {
  Scenario next = scenario;
  const auto inside = [&](Cell c) { return inside_stencil(stencil, scenario.width, scenario.height, c); };
  const auto outside = [&](Cell c) { return !inside(c); };
  if (outside(next.base)) {
    std::optional<Cell> nearest;
    long best = std::numeric_limits<long>::max();
    for (int y = 0; y < next.height; ++y) {
      for (int x = 0; x < next.width; ++x) {
        const Cell c{x, y};
        if (!inside(c) || (content_at(next, c) != CellContent::Free && content_at(next, c) != CellContent::NoFly)) {
          continue;
        }
        const long dx = x - next.base.x, dy = y - next.base.y;
        if (dx * dx + dy * dy < best) {
          best = dx * dx + dy * dy;
          nearest = c;
        }
      }
    }
    if (!nearest) return std::nullopt;
    next.base = *nearest;
  }
  for (std::vector<Cell>* cells : {&next.fires, &next.obstacles, &next.pois}) std::erase_if(*cells, outside);
  next.no_fly.clear();
  for (int y = 0; y < next.height; ++y) {
    for (int x = 0; x < next.width; ++x) {
      if (outside({x, y})) next.no_fly.push_back({x, y});
    }
  }
  return next;
}

}  // namespace farlab::app
