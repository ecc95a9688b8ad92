#pragma once

#include <imgui.h>

#include <functional>
#include <memory>
#include <string>

#include "render/fonts.h"
#include "render/image.h"

struct ImGuiContext;

namespace farlab::render {

class OffscreenTarget;

// Draws one frame: everything into `dl`, which covers the frame from (0, 0) to `size`.
using DrawFrame = std::function<void(ImDrawList* dl, ImVec2 size, const Fonts& fonts)>;

// The headless frame helper: an offscreen target, an ImGui context of its own with figure fonts
// sized for the frame, and the ImGui OpenGL3 backend that draws the frame's draw list into the
// target, the same backend the window draws with. Keep one for all the frames of a video.
class OffscreenRenderer {
 public:
  // Throws std::runtime_error when no offscreen OpenGL context can be made. `label_px` <= 0
  // sizes the text for the frame (label_px_for).
  OffscreenRenderer(int width, int height, float label_px = 0);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  const Fonts& fonts() const { return fonts_; }
  // Why the figure fonts could not be loaded; empty when they were.
  const std::string& font_warning() const { return font_warning_; }
  // Renders one frame on a paper-white background (palette::kPaper: figures drawn into it need
  // not paint their own) and returns its pixels, valid until the next call.
  const Image& render(const DrawFrame& draw);

 private:
  std::unique_ptr<OffscreenTarget> target_;
  ImGuiContext* context_ = nullptr;
  bool backend_ready_ = false;
  Fonts fonts_;
  std::string font_warning_;
  Image image_;
};

}  // namespace farlab::render
