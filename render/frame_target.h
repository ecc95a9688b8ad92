#pragma once

#include "render/image.h"

namespace farlab::render {

// Something OpenGL draws one frame into and gives its pixels back: the OSMesa target headless,
// a framebuffer object in the window. FrameRenderer draws the same figures into either.
class FrameTarget {
 public:
  virtual ~FrameTarget() = default;

  virtual int width() const = 0;
  virtual int height() const = 0;
  // Makes OpenGL draw into this target on the calling thread.
  virtual void make_current() = 0;
  // Gives back what make_current took over (a window's framebuffer); nothing by default.
  virtual void release() {}
  // Waits for drawing to finish and copies the frame into `out`, rows top to bottom.
  virtual void pixels(Image& out) const = 0;
};

}  // namespace farlab::render
