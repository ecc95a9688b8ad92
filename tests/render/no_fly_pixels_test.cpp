#include <gtest/gtest.h>

#include <algorithm>

#include "render/legend.h"
#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/png_file.h"
#include "render/scene_figure.h"
#include "sim/field.h"
#include "sim/map_text.h"
#include "tests/render/render_test_support.h"

namespace farlab {
namespace {

using namespace render;

class NoFlyPixels : public testing::TempFolderTest {
 protected:
  Image render(const SceneFigure& figure, FieldView& view, int side = 900) {
    OffscreenRenderer renderer(side, side);
    view = layout_scene_figure(ImVec2(0, 0), ImVec2(side, side), figure, renderer.fonts()).field;
    write_png_file(path("figure.png"), renderer.render([&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
      draw_scene_figure(dl, ImVec2(0, 0), size, figure, fonts);
    }));
    return testing::load_png(path("figure.png"));
  }
  static std::uint32_t at(const Image& image, const FieldView& v, Cell c, float fx, float fy) {
    const ImVec2 p = v.at(c, fx, fy);
    return image.rgb(static_cast<int>(p.x), static_cast<int>(p.y));
  }
};

Field shaped(const char* text) { return Field(map_scenario(parse_map_text(text, "m"), MapFormat::Text, "m", "m")); }

TEST_F(NoFlyPixels, NoFlyCellsAreHatchedGreyOutsideTheAreaAndInTheLegend) {
  const Field field = shaped("B..XX\n.P.XX\n...P.\nXX...\n");
  const SceneFigure figure = episode_figure(field, {}, "");
  FieldView v;
  const Image image = render(figure, v);
  // Between two hatch lines (x + y = 0.5 and 0.75 of the cell) the fill; on x + y = 1 the hatch.
  EXPECT_TRUE(testing::near_color(at(image, v, {4, 0}, 0.35f, 0.28f), palette::kNoFly));
  EXPECT_TRUE(testing::near_color(at(image, v, {4, 0}, 0.5f, 0.5f), palette::kNoFlyHatch, 30));
  EXPECT_TRUE(testing::near_color(at(image, v, {0, 3}, 0.35f, 0.28f), palette::kNoFly));
  EXPECT_TRUE(testing::near_color(at(image, v, {2, 2}, 0.5f, 0.5f), palette::kPaper));
  // The area's outline runs between (2, 0) and the no-fly cell (3, 0), not inside the no-fly block.
  EXPECT_TRUE(testing::near_color(at(image, v, {3, 0}, 0.0f, 0.5f), palette::kFrame, 12));
  EXPECT_FALSE(testing::near_color(at(image, v, {4, 0}, 0.0f, 0.35f), palette::kFrame, 12));
  const auto& legend = figure.legend;
  EXPECT_TRUE(
      std::any_of(legend.begin(), legend.end(), [](const LegendItem& i) { return i.symbol == LegendSymbol::NoFly; }));
  EXPECT_NE(figure.subtitle.find("(14 cells to fly)"), std::string::npos) << figure.subtitle;
}

TEST_F(NoFlyPixels, AFieldWithoutNoFlyCellsHasNoNoFlyLegend) {
  const Field field = shaped("B..\n.P.\n");
  const auto legend = episode_figure(field, {}, "").legend;
  EXPECT_TRUE(
      std::none_of(legend.begin(), legend.end(), [](const LegendItem& i) { return i.symbol == LegendSymbol::NoFly; }));
}

}  // namespace
}  // namespace farlab
