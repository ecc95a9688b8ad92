#pragma once

#include "render/frame_target.h"

namespace farlab::app {

// A FrameTarget in the window's own OpenGL context: a framebuffer object with an RGBA8 colour
// renderbuffer, so figures and video frames are drawn at their own size, off screen, with the
// window's libGL (it cannot link OSMesa). Make, use and destroy it with that context current.
class FramebufferTarget : public render::FrameTarget {
 public:
  // Throws std::runtime_error when the driver cannot make a complete width x height framebuffer.
  FramebufferTarget(int width, int height);
  ~FramebufferTarget() override;
  FramebufferTarget(const FramebufferTarget&) = delete;
  FramebufferTarget& operator=(const FramebufferTarget&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  // Binds the framebuffer for drawing and reading, remembering the bindings and viewport it replaces.
  void make_current() override;
  // Restores the bindings and viewport make_current replaced: the window draws on where it was.
  void release() override;
  // Reads the framebuffer back, rows top to bottom; the read binding is left as it was.
  void pixels(render::Image& out) const override;

 private:
  int width_, height_;
  unsigned framebuffer_ = 0;
  unsigned colour_ = 0;  // the renderbuffer
  int previous_draw_ = 0, previous_read_ = 0;
  int previous_viewport_[4] = {};
};

}  // namespace farlab::app
