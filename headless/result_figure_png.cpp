#include "headless/result_figure_png.h"

#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "render/offscreen_renderer.h"
#include "render/png_file.h"

namespace farlab::headless {

experiment::FigurePainter result_figure_painter() {
  auto renderer = std::make_shared<std::unique_ptr<render::OffscreenRenderer>>();
  return [renderer](const std::filesystem::path& png, const experiment::ResultFigure& figure) {
    if (!*renderer) {
      *renderer = std::make_unique<render::OffscreenRenderer>(experiment::kFigureWidth, experiment::kFigureHeight);
      if (!(*renderer)->font_warning().empty())
        fmt::print(stderr, "farlab-headless: warning: {}\n", (*renderer)->font_warning());
    }
    const render::Image& image = (*renderer)->render([&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
      render::draw_results_figure(dl, ImVec2(0, 0), size, figure.rows, fonts, false);
    });
    render::write_png_file(png, image);
  };
}

}  // namespace farlab::headless
