#pragma once

namespace farlab::app {

// A point or an extent in the field view's pixels.
struct ViewPoint {
  float x = 0;
  float y = 0;
  friend bool operator==(ViewPoint, ViewPoint) = default;
};

// The field view's zoom and scroll: at zoom 1 the figure fits its pane; above it the figure is
// that many times the pane, of which the pane shows the part at `scroll`. Zooming keeps the
// point under the mouse (or the pane's centre) in place; the scroll never leaves the figure.
class ViewZoom {
 public:
  // A 64 x 64 field at this zoom has cells of about 80 px in a 700 px pane.
  static constexpr float kMax = 8;

  float zoom() const { return zoom_; }
  // The figure's top-left corner is this far up and left of the pane's.
  ViewPoint scroll() const { return scroll_; }
  ViewPoint pane() const { return pane_; }
  // The pane's size this frame (a resized window keeps the scroll within the figure).
  void set_pane(ViewPoint size);
  // Scales the zoom by `factor` (kept within 1 to kMax) about `at`, a point of the pane from
  // its top-left corner.
  void zoom_by(float factor, ViewPoint at);
  // Moves the figure by (dx, dy) pixels in the pane (a drag; the wheel).
  void pan(float dx, float dy);

 private:
  void clamp();

  float zoom_ = 1;
  ViewPoint scroll_{};
  ViewPoint pane_{};
};

}  // namespace farlab::app
