#pragma once

#include <imgui.h>

#include <functional>
#include <memory>
#include <string>

#include "render/fonts.h"
#include "render/frame_target.h"
#include "render/image.h"

struct ImGuiContext;

namespace farlab::render {

// Draws one frame: everything into `dl`, which covers the frame from (0, 0) to `size`.
using DrawFrame = std::function<void(ImDrawList* dl, ImVec2 size, const Fonts& fonts)>;

// Draws ImGui frames into a target: an ImGui context of its own with figure fonts sized for the
// frame, and the ImGui OpenGL3 backend, the same backend the window draws with, so a picture
// comes out alike wherever it is made. The caller's ImGui context stays current around every
// call. Its OpenGL calls go to whatever GL the executable links (libGL or libOSMesa). Keep one
// for all the frames of a video.
class FrameRenderer {
 public:
  // Throws std::runtime_error when the OpenGL3 backend cannot start on the target. `label_px`
  // <= 0 sizes the text for the frame (label_px_for).
  explicit FrameRenderer(std::unique_ptr<FrameTarget> target, float label_px = 0);
  virtual ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  const Fonts& fonts() const { return fonts_; }
  // Why the figure fonts could not be loaded; empty when they were.
  const std::string& font_warning() const { return font_warning_; }
  // Renders one frame on a paper-white background (palette::kPaper: figures drawn into it need
  // not paint their own) and returns its pixels, valid until the next call.
  const Image& render(const DrawFrame& draw);

 private:
  std::unique_ptr<FrameTarget> target_;
  ImGuiContext* context_ = nullptr;
  Fonts fonts_;
  std::string font_warning_;
  Image image_;
};

}  // namespace farlab::render
