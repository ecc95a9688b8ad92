#include "app/view_zoom.h"

#include <algorithm>
#include <utility>

namespace farlab::app {

void ViewZoom::zoom_by(float factor, ViewPoint at, ViewPoint scroll) {
  const float next = std::clamp(zoom_ * factor, 1.0f, kMax);
  const float scale = next / zoom_;
  zoom_ = next;
  // The figure point under `at` is at + scroll; after scaling it is (at + scroll) * scale.
  scroll_ =
      ViewPoint{std::max(0.0f, (at.x + scroll.x) * scale - at.x), std::max(0.0f, (at.y + scroll.y) * scale - at.y)};
}

std::optional<ViewPoint> ViewZoom::take_scroll() { return std::exchange(scroll_, std::nullopt); }

}  // namespace farlab::app
