#include "app/view_zoom.h"

#include <gtest/gtest.h>

namespace farlab::app {
namespace {

TEST(ViewZoom, KeepsThePointUnderTheMouseInPlace) {
  ViewZoom zoom;
  EXPECT_EQ(zoom.zoom(), 1);
  EXPECT_FALSE(zoom.take_scroll());
  // The pane's point (100, 50) is the figure's (100, 50); at zoom 2 that is (200, 100).
  zoom.zoom_by(2, {100, 50}, {0, 0});
  EXPECT_EQ(zoom.zoom(), 2);
  EXPECT_EQ(zoom.take_scroll(), (ViewPoint{100, 50}));
  EXPECT_FALSE(zoom.take_scroll()) << "set once";
  // Scrolled to (100, 50), the pane's corner is the figure's (100, 50): at zoom 8 (kept at the
  // most, a factor of 4) it is (400, 200).
  zoom.zoom_by(10, {0, 0}, {100, 50});
  EXPECT_EQ(zoom.zoom(), ViewZoom::kMax);
  EXPECT_EQ(zoom.take_scroll(), (ViewPoint{400, 200}));
}

TEST(ViewZoom, ZoomingOutStopsAtTheFieldThatFits) {
  ViewZoom zoom;
  zoom.zoom_by(4, {0, 0}, {0, 0});
  zoom.zoom_by(0.1f, {200, 100}, {600, 300});
  EXPECT_EQ(zoom.zoom(), 1);
  EXPECT_EQ(zoom.take_scroll(), (ViewPoint{0, 0})) << "(800, 400) / 4 - (200, 100)";
}

}  // namespace
}  // namespace farlab::app
