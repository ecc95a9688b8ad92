#pragma once

#include <memory>

#include "render/frame_target.h"

namespace farlab::render {

// An OpenGL core-profile context that draws into memory, with no display and no GPU (OSMesa).
// The only code that knows OSMesa, behind the narrow FrameTarget interface, so that another
// target (EGL surfaceless, once OSMesa leaves Mesa) can stand beside it.
class OffscreenTarget : public FrameTarget {
 public:
  // A width x height RGBA target with an OpenGL 3.3 or later core context, made current;
  // throws std::runtime_error when none can be made.
  static std::unique_ptr<OffscreenTarget> create(int width, int height);
  ~OffscreenTarget() override;
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  int width() const override;
  int height() const override;
  // Makes this target's context the calling thread's current one.
  void make_current() override;
  void pixels(Image& out) const override;

 private:
  struct Impl;
  explicit OffscreenTarget(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace farlab::render
