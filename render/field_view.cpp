#include "render/field_view.h"

#include <algorithm>
#include <cmath>

namespace farlab::render {

FieldView fit_field(ImVec2 min, ImVec2 max, int width, int height) {
  FieldView v;
  v.width = width;
  v.height = height;
  const float room_x = std::max(0.0f, max.x - min.x), room_y = std::max(0.0f, max.y - min.y);
  v.cell = std::max(1.0f, std::floor(std::min(room_x / width, room_y / height)));
  v.origin = ImVec2(std::round(min.x + 0.5f * (room_x - v.cell * width)),
                    std::round(min.y + 0.5f * (room_y - v.cell * height)));
  return v;
}

}  // namespace farlab::render
