#include "app/view_zoom.h"

#include <gtest/gtest.h>

namespace farlab::app {
namespace {

ViewZoom pane(float width, float height) {
  ViewZoom zoom;
  zoom.set_pane({width, height});
  return zoom;
}

TEST(ViewZoom, KeepsThePointUnderTheMouseInPlace) {
  ViewZoom zoom = pane(400, 300);
  EXPECT_EQ(zoom.zoom(), 1);
  EXPECT_EQ(zoom.scroll(), (ViewPoint{0, 0}));
  // The pane's point (100, 50) is the figure's (100, 50); at zoom 2 that is (200, 100).
  zoom.zoom_by(2, {100, 50});
  EXPECT_EQ(zoom.zoom(), 2);
  EXPECT_EQ(zoom.scroll(), (ViewPoint{100, 50}));
  // Zoom kept at the most: a factor of 4 about the pane's corner, the figure's (100, 50).
  zoom.zoom_by(10, {0, 0});
  EXPECT_EQ(zoom.zoom(), ViewZoom::kMax);
  EXPECT_EQ(zoom.scroll(), (ViewPoint{400, 200}));
}

TEST(ViewZoom, TheScrollStaysOnTheFigure) {
  ViewZoom zoom = pane(400, 300);
  zoom.pan(-50, -50);
  EXPECT_EQ(zoom.scroll(), (ViewPoint{0, 0})) << "at zoom 1 the figure fits: nothing to scroll";
  zoom.zoom_by(2, {400, 300});  // about the bottom-right corner: the figure's bottom-right quarter
  EXPECT_EQ(zoom.scroll(), (ViewPoint{400, 300}));
  zoom.pan(-100, 0);
  EXPECT_EQ(zoom.scroll(), (ViewPoint{400, 300})) << "the figure's right edge is at the pane's";
  zoom.pan(150, 100);
  EXPECT_EQ(zoom.scroll(), (ViewPoint{250, 200}));
  zoom.set_pane({200, 100});
  EXPECT_EQ(zoom.scroll(), (ViewPoint{200, 100})) << "a smaller pane: a smaller figure";
  zoom.zoom_by(0.1f, {100, 50});
  EXPECT_EQ(zoom.zoom(), 1);
  EXPECT_EQ(zoom.scroll(), (ViewPoint{0, 0}));
}

}  // namespace
}  // namespace farlab::app
