// farlab: the interactive lab window. For now a placeholder in the standard Dear ImGui GLFW +
// OpenGL3 frame loop; --quit-after-frames and --screenshot let tests run it unattended.

#include <GLFW/glfw3.h>  // also declares the GL 1.x functions used here
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <stb_image_write.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace {

constexpr int kWindowWidth = 1280;
constexpr int kWindowHeight = 720;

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

void DrawPlaceholder(const char* renderer) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + 40, viewport->WorkPos.y + 40), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(520, 160), ImGuiCond_FirstUseEver);
  ImGui::Begin("farlab");
  ImGui::Text("farlab %s", FARLAB_VERSION);
  ImGui::Separator();
  ImGui::TextWrapped("The lab window arrives with a later issue.");
  ImGui::TextWrapped("Meanwhile farlab-headless generates and evaluates fields from the command line.");
  ImGui::Spacing();
  ImGui::TextDisabled("OpenGL renderer: %s", renderer);
  ImGui::End();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"farlab: fire-and-rescue UAV path planning lab (window)"};
  cli.set_version_flag("--version", FARLAB_VERSION);
  int quit_after_frames = 0;
  std::string screenshot_path;
  CLI::Option* quit_option =
      cli.add_option("--quit-after-frames", quit_after_frames, "Close the window after drawing N frames")
          ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  cli.add_option("--screenshot", screenshot_path, "Write the last frame drawn to this PNG file")
      ->needs(quit_option);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help and version exit 0; bad usage exits 2 (SPEC section 6).
    return cli.exit(e) == 0 ? 0 : 2;
  }

  glfwSetErrorCallback(OnGlfwError);
  if (!glfwInit()) {
    std::fprintf(stderr, "farlab: cannot open a window (%s); farlab-headless runs without one\n",
                 last_glfw_error.c_str());
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  GLFWwindow* window = glfwCreateWindow(kWindowWidth, kWindowHeight, "farlab", nullptr, nullptr);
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
  // Settings will live in one file at a known path (a later issue), never imgui.ini in the
  // working directory.
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  if (!ImGui_ImplOpenGL3_Init("#version 330")) {
    std::fprintf(stderr, "farlab: cannot initialise the ImGui OpenGL3 renderer\n");
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return 1;
  }
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (renderer == nullptr) renderer = "unknown";

  int exit_code = 0;
  const ImVec4 clear_color(0.10f, 0.11f, 0.13f, 1.00f);
  for (int frame = 1; !glfwWindowShouldClose(window); ++frame) {
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    DrawPlaceholder(renderer);
    ImGui::Render();

    int width = 0;
    int height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    glViewport(0, 0, width, height);
    glClearColor(clear_color.x, clear_color.y, clear_color.z, clear_color.w);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    const bool last_frame = quit_after_frames > 0 && frame >= quit_after_frames;
    if (last_frame && !screenshot_path.empty() && !WriteScreenshot(screenshot_path, width, height)) {
      std::fprintf(stderr, "farlab: cannot write the screenshot %s\n", screenshot_path.c_str());
      exit_code = 1;
    }
    glfwSwapBuffers(window);
    if (last_frame) glfwSetWindowShouldClose(window, GLFW_TRUE);
  }

  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exit_code;
}
