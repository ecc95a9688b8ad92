#include "headless/result_figure_png.h"

#include <map>
#include <memory>
#include <utility>

#include "headless/figure_png.h"
#include "render/png_file.h"

namespace farlab::headless {

experiment::FigurePainter result_figure_painter() {
  // A renderer per figure size, its text sized as in one preset's figure of Figures 7-9.
  auto renderers = std::make_shared<std::map<std::pair<int, int>, std::unique_ptr<render::OffscreenRenderer>>>();
  return [renderers](const std::filesystem::path& png, const experiment::ResultFigure& figure) {
    auto& renderer = (*renderers)[{figure.width, figure.height}];
    if (!renderer)
      renderer = make_offscreen_renderer(figure.width, figure.height,
                                         render::label_px_for(experiment::kFigureWidth, experiment::kFigureHeight));
    const render::Image& image = renderer->render([&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
      render::draw_results_figure(dl, ImVec2(0, 0), size, figure.rows, figure.charts, fonts, false);
    });
    render::write_png_file(png, image);
  };
}

}  // namespace farlab::headless
