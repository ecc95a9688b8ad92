#include "headless/result_figure_png.h"

#include <memory>

#include "headless/figure_png.h"
#include "render/png_file.h"

namespace farlab::headless {

experiment::FigurePainter result_figure_painter() {
  auto renderer = std::make_shared<std::unique_ptr<render::OffscreenRenderer>>();
  return [renderer](const std::filesystem::path& png, const experiment::ResultFigure& figure) {
    if (!*renderer) *renderer = make_offscreen_renderer(experiment::kFigureWidth, experiment::kFigureHeight);
    const render::Image& image = (*renderer)->render([&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
      render::draw_results_figure(dl, ImVec2(0, 0), size, figure.rows, fonts, false);
    });
    render::write_png_file(png, image);
  };
}

}  // namespace farlab::headless
