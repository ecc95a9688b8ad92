#include "headless/figure_png.h"

#include <fmt/format.h>

#include <cstdio>

#include "render/offscreen_renderer.h"
#include "render/png_file.h"

namespace farlab::headless {

void write_figure_png(const std::filesystem::path& path, const render::SceneFigure& figure, int width, int height) {
  render::OffscreenRenderer renderer(width, height);
  if (!renderer.font_warning().empty()) fmt::print(stderr, "farlab-headless: warning: {}\n", renderer.font_warning());
  const render::Image& image = renderer.render([&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
    render::draw_scene_figure(dl, ImVec2(0, 0), size, figure, fonts, false);  // cleared to paper
  });
  render::write_png_file(path, image);
}

}  // namespace farlab::headless
