#pragma once

#include "render/frame_renderer.h"

namespace farlab::render {

// The headless frame helper: a FrameRenderer drawing into an OSMesa offscreen target
// (OffscreenTarget) of width x height. Keep one for all the frames of a video.
class OffscreenRenderer : public FrameRenderer {
 public:
  // Throws std::runtime_error when no offscreen OpenGL context can be made. `label_px` <= 0
  // sizes the text for the frame (label_px_for).
  OffscreenRenderer(int width, int height, float label_px = 0);
};

}  // namespace farlab::render
