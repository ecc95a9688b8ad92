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
  render::write_png_file(path, render::render_scene_figure(*renderer, figure));
}

}  // namespace farlab::headless
