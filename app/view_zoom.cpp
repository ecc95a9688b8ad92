#include "app/view_zoom.h"

#include <algorithm>

namespace farlab::app {

void ViewZoom::set_pane(ViewPoint size) {
  pane_ = size;
  clamp();
}

void ViewZoom::zoom_by(float factor, ViewPoint at) {
  const float next = std::clamp(zoom_ * factor, 1.0f, kMax);
  const float scale = next / zoom_;
  zoom_ = next;
  // The figure's point under `at` is at + scroll; scaled, it is (at + scroll) * scale.
  scroll_ = {(at.x + scroll_.x) * scale - at.x, (at.y + scroll_.y) * scale - at.y};
  clamp();
}

void ViewZoom::pan(float dx, float dy) {
  scroll_ = {scroll_.x - dx, scroll_.y - dy};
  clamp();
}

void ViewZoom::clamp() {
  scroll_ = {std::clamp(scroll_.x, 0.0f, pane_.x * (zoom_ - 1)), std::clamp(scroll_.y, 0.0f, pane_.y * (zoom_ - 1))};
}

}  // namespace farlab::app
