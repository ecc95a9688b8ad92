// Exact pixels (issue 21): FNV-1a 64 hashes of the RGBA bytes of a Figure 6 scene, of a sheet of
// every mark and legend symbol, of a curves chart and of a results chart, as farlab-headless draws
// them. Besides farlab's drawing they pin what draws it: Mesa's llvmpipe (22.3, held to SSE4.1 by
// the offscreen target), libimgui.a's font rasteriser (1.86), the DejaVu fonts and stb's PNG
// encoder. After a change to any of those, or a change of farlab's pictures meant to be, look at
// the pictures (FARLAB_KEEP_TEST_FILES=1 keeps them) and pin the hashes the failures print.
#include <GL/gl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "render/curves_figure.h"
#include "render/legend.h"
#include "render/marks.h"
#include "render/offscreen_renderer.h"
#include "render/png_file.h"
#include "render/results_figure.h"
#include "render/scene_figure.h"
#include "sim/field.h"
#include "tests/render/render_test_support.h"

namespace farlab {
namespace {

using namespace render;

std::string fnv1a(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

std::string fnv1a(const Image& image) {
  return fnv1a(std::string_view(reinterpret_cast<const char*>(image.rgba.data()), image.rgba.size()));
}

class RenderGolden : public testing::TempFolderTest {
 protected:
  // Draws a width x height frame, keeps it as `name`.png, and returns its pixels.
  Image render(const std::string& name, int width, int height, const DrawFrame& draw) {
    OffscreenRenderer renderer(width, height);
    EXPECT_TRUE(renderer.fonts().true_type) << renderer.font_warning();
    const Image& image = renderer.render([&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
      gl_ = fmt::format("{}, {}", reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
                        reinterpret_cast<const char*>(glGetString(GL_VERSION)));
      draw(dl, size, fonts);
    });
    write_png_file(path(name + ".png"), image);
    return image;
  }
  // What drew the pictures, for a failure's message.
  std::string drawn_by() const { return "drawn by " + gl_ + "; the picture is " + dir_.string(); }

  std::string gl_;
};

// A 7x6 field with a bit of everything: fire, obstacles, no-fly cells, PoIs of each class.
//   B . P F . . N
//   . . . F O . N
//   P . . . . P .
//   . O . P . . .
//   . . . . . . P
//   P . . N N . .
Scenario golden_scenario() {
  Scenario s;
  s.name = "golden";
  s.width = 7;
  s.height = 6;
  s.fires = {{3, 0}, {3, 1}};
  s.obstacles = {{4, 1}, {1, 3}};
  s.pois = {{2, 0}, {0, 2}, {5, 2}, {3, 3}, {6, 4}, {0, 5}};
  s.no_fly = {{6, 0}, {6, 1}, {3, 5}, {4, 5}};
  return s;
}

// East to a PoI, into the fire (a collision), down and along to two more PoIs, a U-turn, on to
// a fourth; the frame after step 12 has the UAV in flight.
std::vector<Action> golden_flight() {
  using A = Action;
  return {A::East, A::East, A::East,  A::South, A::South, A::East,  A::South,
          A::East, A::East, A::North, A::South, A::East,  A::South, A::West};
}

TEST_F(RenderGolden, Figure6Scene) {
  const Field field(golden_scenario());
  SceneFigure figure = episode_frame(field, replay(field, golden_flight()), "hand", 12);
  ASSERT_EQ(figure.scene.collisions.size(), 1u);
  ASSERT_EQ(figure.scene.flights.size(), 1u);
  ASSERT_TRUE(figure.scene.flights[0].uav);
  // A learner's greedy action in every free cell, in turn each of the five, and its value.
  CellOverlay overlay;
  for (int i = 0; i < field.cell_count(); ++i) {
    overlay.greedy.push_back(static_cast<Action>(i % 5));
    overlay.value.push_back(i % 4 == 0 ? NAN : 0.25 * (i % 9));
  }
  figure.scene.overlay = overlay;
  figure.legend = scene_legend(figure.scene);
  const Image image = render("figure6", 900, 900, [&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
    draw_scene_figure(dl, ImVec2(0, 0), size, figure, fonts, false);  // as render_scene_figure
  });
  EXPECT_EQ(fnv1a(image), "539f68cc77069dfa") << drawn_by();
  EXPECT_EQ(fnv1a(encode_png(image)), "4a05c0b6efe20c96") << drawn_by();
}

// A forecast's chances as plain numbers from integer arithmetic on the same field: every tint
// from clear to deep red, and rings from none to full round PoIs of each class; above it the
// rings at three sizes.
TEST_F(RenderGolden, ForecastScene) {
  const Field field(golden_scenario());
  SceneFigure figure = episode_figure(field, {}, "");
  FireChances chances{4, 1000, {}, {0.0, 0.004, 0.25, 0.5, 0.995, 1.0}};
  for (int i = 0; i < field.cell_count(); ++i) chances.burning.push_back((i * 7 % 11) / 10.0);
  figure.scene.forecast = chances;
  figure.legend = scene_legend(figure.scene);
  const Image image = render("forecast", 900, 980, [&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
    draw_scene_figure(dl, ImVec2(0, 80), size, figure, fonts, false);
    float x = 10;
    for (const float side : {14.0f, 30.0f, 64.0f}) {
      for (const double chance : chances.lost) {
        draw_poi(dl, ImVec2(x, 10), side, Risk::Low, false, {}, fonts);
        draw_lost_chance(dl, ImVec2(x, 10), side, chance, fonts);
        x += side + 6;
      }
    }
  });
  EXPECT_EQ(fnv1a(image), "a024f1f346992f70") << drawn_by();
}

TEST_F(RenderGolden, EveryMarkAndLegendSymbol) {
  std::vector<LegendItem> legend;
  for (int s = 0; s <= static_cast<int>(LegendSymbol::FaintLine); ++s)
    legend.push_back({static_cast<LegendSymbol>(s), "symbol " + std::to_string(s), 0x2166AC});
  const Image image = render("marks", 1000, 300, [&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
    float y = 10;
    for (const float side : {14.0f, 30.0f, 64.0f}) {
      float x = 10;
      const auto next = [&] {
        const ImVec2 at(x, y);
        x += side + 6;
        return at;
      };
      draw_fire(dl, next(), side);
      draw_obstacle(dl, next(), side);
      draw_base(dl, next(), side);
      draw_no_fly(dl, next(), side);
      draw_poi(dl, next(), side, Risk::High, false, {}, fonts);
      draw_poi(dl, next(), side, Risk::Moderate, true, "17", fonts);
      draw_poi(dl, next(), side, Risk::Low, true, {}, fonts);  // a check mark
      draw_lost_poi(dl, next(), side);
      draw_uav(dl, next(), side);
      const ImVec2 c = next();
      draw_collision(dl, ImVec2(c.x + 0.5f * side, c.y + 0.5f * side), side);
      for (const ImVec2 d : {ImVec2(1, 0), ImVec2(0, 1), ImVec2(-1, 0), ImVec2(0, -1)}) {
        const ImVec2 a = next();
        draw_arrowhead(dl, ImVec2(a.x + 0.5f * side * (1 + d.x), a.y + 0.5f * side * (1 + d.y)), d, 0.6f * side,
                       0.5f * side, im(palette::kArrow));
      }
      y += side + 10;
    }
    draw_legend(dl, ImVec2(10, y), size.x - 20, legend, fonts);
  });
  EXPECT_EQ(fnv1a(image), "86eb276d18adde70") << drawn_by();
}

// 300 episodes of made-up curves, from integer arithmetic alone: a faint line per episode, spiky,
// under the moving mean.
CurveTable golden_curves() {
  CurveTable t;
  t.names = {"episode", "steps", "collisions", "reward", "visited"};
  t.columns.resize(t.names.size());
  for (int i = 1; i <= 300; ++i) {
    const int wobble = (i * 37) % 50;
    t.columns[0].push_back(i);
    t.columns[1].push_back(20 + wobble + (i % 7 == 0 ? 60 : 0) - i / 10);
    t.columns[2].push_back(i % 11 == 0 ? 1 : 0);
    t.columns[3].push_back(0.5 * i - wobble);
    t.columns[4].push_back((i * 13) % 9 + i / 60);
  }
  return t;
}

TEST_F(RenderGolden, CurvesChart) {
  const CurveTable table = golden_curves();
  const Image image = render("curves", 1000, 750, [&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
    draw_curves_figure(dl, ImVec2(0, 0), size, table, "Training of hand on golden", fonts);
  });
  EXPECT_EQ(fnv1a(image), "296f2bbbcb7c2ae9") << drawn_by();
}

TEST_F(RenderGolden, ResultsChart) {
  std::vector<ResultRow> rows;
  const std::array<std::string, 3> planners = {"qlearning", "ddqn", "oracle"};
  for (int c = 0; c < 2; ++c)
    for (int p = 0; p < 3; ++p)
      rows.push_back({"forest8", c == 0 ? "16 PoIs" : "8 PoIs\n4 fires", planners[p],
                      MeanStd{0.55 + 0.15 * p - 0.1 * c, 0.05 * (p + c)}, MeanStd{1 - 0.1 * c * p, 0.02 * p},
                      MeanStd{0.3 + 0.1 * p + 0.05 * c, 0.03}, 3});
  const Image image = render("results", 1200, 520, [&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
    draw_results_figure(dl, ImVec2(0, 0), size, rows, paper_charts(rows), fonts);
  });
  EXPECT_EQ(fnv1a(image), "05ab635d0c2a8f1a") << drawn_by();
}

}  // namespace
}  // namespace farlab
