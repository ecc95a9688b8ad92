#include "render/offscreen_renderer.h"

#include "render/offscreen_target.h"

namespace farlab::render {

OffscreenRenderer::OffscreenRenderer(int width, int height, float label_px)
    : FrameRenderer(OffscreenTarget::create(width, height), label_px) {}

}  // namespace farlab::render
