#include "render/frame_renderer.h"

#include <GL/gl.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>

#include "render/palette.h"

namespace farlab::render {

namespace {

// Makes an ImGui context current for a scope and restores the previous one: a window holds its own.
class CurrentContext {
 public:
  explicit CurrentContext(ImGuiContext* context) : previous_(ImGui::GetCurrentContext()) {
    ImGui::SetCurrentContext(context);
  }
  ~CurrentContext() { ImGui::SetCurrentContext(previous_); }
  CurrentContext(const CurrentContext&) = delete;
  CurrentContext& operator=(const CurrentContext&) = delete;

 private:
  ImGuiContext* previous_;
};

// Draws into a target for a scope, giving back what it took over even when drawing throws.
class OnTarget {
 public:
  explicit OnTarget(FrameTarget& target) : target_(target) { target_.make_current(); }
  ~OnTarget() { target_.release(); }
  OnTarget(const OnTarget&) = delete;
  OnTarget& operator=(const OnTarget&) = delete;

 private:
  FrameTarget& target_;
};

}  // namespace

FrameRenderer::FrameRenderer(std::unique_ptr<FrameTarget> target, float label_px) : target_(std::move(target)) {
  const int width = target_->width(), height = target_->height();
  // Saved before CreateContext, which makes the new context current when there is none: left
  // current, it would dangle once destroyed.
  CurrentContext current(ImGui::GetCurrentContext());
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the working directory
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  fonts_ = add_figure_fonts(*io.Fonts, label_px > 0 ? label_px : label_px_for(width, height), &font_warning_);
  // Built now, not at the first frame: text is measured (layouts) before anything is drawn.
  io.Fonts->Build();
  OnTarget on(*target_);
  if (!ImGui_ImplOpenGL3_Init("#version 330")) {
    ImGui::DestroyContext(context_);
    throw std::runtime_error("cannot initialise the ImGui OpenGL3 renderer on the frame target");
  }
}

FrameRenderer::~FrameRenderer() {
  CurrentContext current(context_);
  OnTarget on(*target_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
}

const Image& FrameRenderer::render(const DrawFrame& draw) {
  CurrentContext current(context_);
  OnTarget on(*target_);
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  draw(ImGui::GetBackgroundDrawList(), size, fonts_);
  ImGui::Render();
  glViewport(0, 0, target_->width(), target_->height());
  glClearColor(((palette::kPaper >> 16) & 0xFF) / 255.0f, ((palette::kPaper >> 8) & 0xFF) / 255.0f,
               (palette::kPaper & 0xFF) / 255.0f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  target_->pixels(image_);
  return image_;
}

}  // namespace farlab::render
