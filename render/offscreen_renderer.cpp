#include "render/offscreen_renderer.h"

#include <GL/gl.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>

#include "render/offscreen_target.h"
#include "render/palette.h"

namespace farlab::render {

namespace {

// Makes a context current for a scope and restores the previous one: a window may hold its own.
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

}  // namespace

OffscreenRenderer::OffscreenRenderer(int width, int height, float label_px) {
  target_ = OffscreenTarget::create(width, height);
  context_ = ImGui::CreateContext();
  CurrentContext current(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the working directory
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  fonts_ = add_figure_fonts(*io.Fonts, label_px > 0 ? label_px : label_px_for(width, height), &font_warning_);
  // Built now, not at the first frame: text is measured (layouts) before anything is drawn.
  io.Fonts->Build();
  if (!ImGui_ImplOpenGL3_Init("#version 330")) {
    ImGui::DestroyContext(context_);
    context_ = nullptr;
    throw std::runtime_error("cannot initialise the ImGui OpenGL3 renderer on the offscreen target");
  }
  backend_ready_ = true;
}

OffscreenRenderer::~OffscreenRenderer() {
  if (!context_) return;
  CurrentContext current(context_);
  target_->make_current();
  if (backend_ready_) ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
}

const Image& OffscreenRenderer::render(const DrawFrame& draw) {
  CurrentContext current(context_);
  target_->make_current();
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
