// farlab: the interactive lab window, in the standard Dear ImGui GLFW + OpenGL3 frame loop.
// --quit-after-frames and --screenshot let tests run it unattended.

#include <GLFW/glfw3.h>  // also declares the GL 1.x functions used here
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <stb_image_write.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "app/settings.h"
#include "app/window/lab.h"
#include "render/fonts.h"

namespace {

// The UI's text size; the field view's labels are drawn at the same size.
constexpr float kLabelPx = 14;
// The shortest time between the starts of two frames: a 60 Hz display's refresh.
constexpr double kFrameSeconds = 1.0 / 60;

std::string last_glfw_error = "unknown error";
bool window_open = false;  // before that, a GLFW error ends up in the one line main() prints

void OnGlfwError(int code, const char* description) {
  last_glfw_error = description != nullptr ? description : "unknown error";
  if (window_open) std::fprintf(stderr, "farlab: GLFW error %d: %s\n", code, last_glfw_error.c_str());
}

// Reads the back buffer (the frame just drawn, before the swap) and writes it as an RGB PNG.
bool WriteScreenshot(const std::string& path, int width, int height) {
  std::vector<unsigned char> pixels(static_cast<size_t>(width) * height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  // OpenGL's rows run bottom to top, PNG's top to bottom.
  const size_t stride = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height / 2; ++y) {
    std::swap_ranges(pixels.begin() + y * stride, pixels.begin() + (y + 1) * stride,
                     pixels.begin() + (height - 1 - y) * stride);
  }
  return stbi_write_png(path.c_str(), width, height, 3, pixels.data(), static_cast<int>(stride)) != 0;
}

// The field the lab opens on: the Forest8 preset's hardest configuration.
std::filesystem::path default_scenario() {
  return std::filesystem::path(FARLAB_ASSET_DIR) / "scenarios" / "forest8-16-8-4-s1.json";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"farlab: fire-and-rescue UAV path planning lab (window)"};
  cli.set_version_flag("--version", FARLAB_VERSION);
  std::string scenario_path;
  int quit_after_frames = 0;
  std::string screenshot_path;
  int width = 0;
  int height = 0;
  std::string frame_log;
  std::string train_planner;
  std::string train_preset;
  cli.add_option("--scenario", scenario_path, "Open this scenario or trajectory file (default: a Forest8 field)");
  CLI::Option* quit_option =
      cli.add_option("--quit-after-frames", quit_after_frames, "Close the window after drawing N frames")
          ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  cli.add_option("--screenshot", screenshot_path, "Write the last frame drawn to this PNG file")->needs(quit_option);
  cli.add_option("--width", width, "Window width (default: as last time, else 1280)")->check(CLI::Range(640, 8192));
  cli.add_option("--height", height, "Window height (default: as last time, else 800)")->check(CLI::Range(480, 8192));
  CLI::Option* train_option =
      cli.add_option("--train", train_planner, "Start training this planner on the field at once (as Train does)");
  cli.add_option("--preset", train_preset, "The preset of --train (default: the planner's first)")->needs(train_option);
  cli.add_option("--frame-times", frame_log, "Log every frame's time (CSV: seconds, frame_ms, training state)");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help and version exit 0; bad usage exits 2 (SPEC section 6).
    return cli.exit(e) == 0 ? 0 : 2;
  }
  if (!scenario_path.empty() && !std::filesystem::is_regular_file(scenario_path)) {
    std::fprintf(stderr, "farlab: --scenario %s: no such file\n", scenario_path.c_str());
    return 2;
  }

  const std::filesystem::path settings_file = farlab::app::settings_path();
  std::string settings_warning;
  farlab::app::Settings settings = farlab::app::load_settings(settings_file, &settings_warning);
  if (!settings_warning.empty()) std::fprintf(stderr, "farlab: warning: %s\n", settings_warning.c_str());
  if (width == 0) width = settings.window_width;
  if (height == 0) height = settings.window_height;

  glfwSetErrorCallback(OnGlfwError);
  if (!glfwInit()) {
    std::fprintf(stderr, "farlab: cannot open a window (%s); farlab-headless runs without one\n",
                 last_glfw_error.c_str());
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  GLFWwindow* window = glfwCreateWindow(width, height, "farlab", nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "farlab: cannot create a window with an OpenGL 3.3 core context (%s)\n",
                 last_glfw_error.c_str());
    glfwTerminate();
    return 1;
  }
  window_open = true;
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  // Settings live in one file at a known path (app/settings.h), never imgui.ini in the
  // working directory.
  io.IniFilename = nullptr;
  if (!settings.layout.empty()) ImGui::LoadIniSettingsFromMemory(settings.layout.c_str(), settings.layout.size());
  std::string font_warning;
  const farlab::render::Fonts fonts = farlab::render::add_figure_fonts(*io.Fonts, kLabelPx, &font_warning);
  if (!font_warning.empty()) std::fprintf(stderr, "farlab: warning: %s\n", font_warning.c_str());
  // The panels read in the field view's label face (the atlas's first font is its title face).
  if (ImFont* label = fonts.get(farlab::render::TextRole::Label)) io.FontDefault = label;
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0;
  style.FrameRounding = 3;
  style.GrabRounding = 3;
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  if (!ImGui_ImplOpenGL3_Init("#version 330")) {
    std::fprintf(stderr, "farlab: cannot initialise the ImGui OpenGL3 renderer\n");
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return 1;
  }

  int exit_code = 0;
  {
    farlab::app::Lab lab(std::move(settings), settings_file, fonts);
    if (!frame_log.empty()) {
      try {
        lab.log_frame_times(frame_log);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "farlab: --frame-times: %s\n", e.what());
        exit_code = 2;
      }
    }
    if (!scenario_path.empty()) {
      lab.open_file(scenario_path);
    } else if (std::filesystem::is_regular_file(default_scenario())) {
      lab.open_file(default_scenario(), farlab::app::Lab::OpenAs::Template);
    }
    if (!train_planner.empty() && exit_code == 0 && !lab.train(train_planner, train_preset)) {
      std::fprintf(stderr, "farlab: --train %s --preset %s: no such planner and preset, or it cannot train here\n",
                   train_planner.c_str(), train_preset.empty() ? "(default)" : train_preset.c_str());
      exit_code = 2;
    }
    const ImVec4 clear_color(0.10f, 0.11f, 0.13f, 1.00f);
    // A bad --frame-times ends the run before its first frame.
    auto frame_start = std::chrono::steady_clock::now();
    for (int frame = 1; exit_code != 2 && !glfwWindowShouldClose(window); ++frame) {
      // Something moving: the next frame when input comes or a display refresh after the last began (a display
      // without vsync, such as Xvfb, would otherwise spin and take the training thread's core). Nothing moving:
      // wait for input, or a tenth of a second for the training thread's news.
      const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - frame_start).count();
      if (frame < 3 || ((lab.animating() || quit_after_frames > 0) && since >= kFrameSeconds)) {
        glfwPollEvents();
      } else {
        glfwWaitEventsTimeout(lab.animating() || quit_after_frames > 0 ? kFrameSeconds - since : 0.1);
      }
      frame_start = std::chrono::steady_clock::now();
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      lab.frame();
      ImGui::Render();

      int fb_width = 0;
      int fb_height = 0;
      glfwGetFramebufferSize(window, &fb_width, &fb_height);
      glViewport(0, 0, fb_width, fb_height);
      glClearColor(clear_color.x, clear_color.y, clear_color.z, clear_color.w);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

      const bool last_frame = quit_after_frames > 0 && frame >= quit_after_frames;
      if (last_frame && !screenshot_path.empty() && !WriteScreenshot(screenshot_path, fb_width, fb_height)) {
        std::fprintf(stderr, "farlab: cannot write the screenshot %s\n", screenshot_path.c_str());
        exit_code = 1;
      }
      glfwSwapBuffers(window);
      lab.record_frame_time(std::chrono::duration<double>(std::chrono::steady_clock::now() - frame_start).count());
      if (last_frame) glfwSetWindowShouldClose(window, GLFW_TRUE);
    }
    glfwGetWindowSize(window, &lab.settings().window_width, &lab.settings().window_height);
    lab.settings().layout = ImGui::SaveIniSettingsToMemory();
    lab.save_settings_now();
  }

  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exit_code;
}
