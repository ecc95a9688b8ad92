#pragma once

#include <optional>

namespace farlab::app {

// A point or an extent in the field view's pixels.
struct ViewPoint {
  float x = 0;
  float y = 0;
  friend bool operator==(ViewPoint, ViewPoint) = default;
};

// The field view's zoom: at 1 the field fits its pane, above it the figure is that many times
// the pane and scrolls. Zooming keeps the point under the mouse (or the pane's centre) in place.
class ViewZoom {
 public:
  // A 64 x 64 field at this zoom has cells of about 80 px in a 700 px pane.
  static constexpr float kMax = 8;

  float zoom() const { return zoom_; }
  // Scales the zoom by `factor` (kept within 1 to kMax) about `at`, a point of the pane (from
  // its top-left corner) while the pane is scrolled by `scroll`; the scroll that keeps `at` on
  // the same point of the figure is then pending.
  void zoom_by(float factor, ViewPoint at, ViewPoint scroll);
  // The scroll to set, once, after a zoom.
  std::optional<ViewPoint> take_scroll();

 private:
  float zoom_ = 1;
  std::optional<ViewPoint> scroll_;
};

}  // namespace farlab::app
