#pragma once

#include <memory>

#include "render/image.h"

namespace farlab::render {

// An OpenGL core-profile context that draws into memory, with no display and no GPU (OSMesa).
// The only code that knows OSMesa, behind this narrow interface, so that another target (EGL
// surfaceless, once OSMesa leaves Mesa) can stand beside it.
class OffscreenTarget {
 public:
  // A width x height RGBA target with an OpenGL 3.3 or later core context, made current;
  // throws std::runtime_error when none can be made.
  static std::unique_ptr<OffscreenTarget> create(int width, int height);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  int width() const;
  int height() const;
  // Makes this target's context the calling thread's current one.
  void make_current();
  // Waits for drawing to finish and copies the frame into `out`, rows top to bottom.
  void pixels(Image& out) const;
  Image pixels() const {
    Image out;
    pixels(out);
    return out;
  }

 private:
  struct Impl;
  explicit OffscreenTarget(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace farlab::render
