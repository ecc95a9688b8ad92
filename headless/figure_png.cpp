#include "headless/figure_png.h"

#include <fmt/format.h>

#include <cstdio>

#include "render/png_file.h"

namespace farlab::headless {

std::unique_ptr<render::OffscreenRenderer> make_offscreen_renderer(int width, int height, float label_px) {
  auto renderer = std::make_unique<render::OffscreenRenderer>(width, height, label_px);
  if (!renderer->font_warning().empty()) fmt::print(stderr, "farlab-headless: warning: {}\n", renderer->font_warning());
  return renderer;
}

void write_figure_png(const std::filesystem::path& path, const render::SceneFigure& figure, int width, int height) {
  const std::unique_ptr<render::OffscreenRenderer> renderer = make_offscreen_renderer(width, height);
  const render::Image& image = renderer->render([&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
    render::draw_scene_figure(dl, ImVec2(0, 0), size, figure, fonts, false);  // cleared to paper
  });
  render::write_png_file(path, image);
}

}  // namespace farlab::headless
