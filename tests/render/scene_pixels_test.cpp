#include <gtest/gtest.h>

#include <cmath>

#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/png_file.h"
#include "render/scene_figure.h"
#include "sim/field.h"
#include "tests/render/render_test_support.h"

namespace farlab {
namespace {

using namespace render;
using testing::small_flight;
using testing::small_scenario;

class ScenePixels : public testing::TempFolderTest {
 protected:
  // Renders a figure to a PNG, reads it back and returns it with the field's place in it.
  std::pair<Image, FieldView> render_figure(const SceneFigure& figure, int w = 900, int h = 900) {
    OffscreenRenderer renderer(w, h);
    EXPECT_TRUE(renderer.fonts().true_type) << renderer.font_warning();
    const FieldView view = layout_scene_figure(ImVec2(0, 0), ImVec2(w, h), figure, renderer.fonts()).field;
    write_png_file(path("figure.png"), renderer.render([&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
      draw_scene_figure(dl, ImVec2(0, 0), size, figure, fonts);
    }));
    return {testing::load_png(path("figure.png")), view};
  }

  static std::uint32_t at(const Image& image, const FieldView& v, Cell c, float fx, float fy) {
    const ImVec2 p = v.at(c, fx, fy);
    return image.rgb(static_cast<int>(p.x), static_cast<int>(p.y));
  }

  // The pixels of cell c in the trajectory's violet.
  static int violet_pixels(const Image& image, const FieldView& v, Cell c) {
    int n = 0;
    for (int y = static_cast<int>(v.corner(c).y); y < static_cast<int>(v.corner(c).y + v.cell); ++y)
      for (int x = static_cast<int>(v.corner(c).x); x < static_cast<int>(v.corner(c).x + v.cell); ++x) {
        const std::uint32_t p = image.rgb(x, y);
        const int r = p >> 16, g = (p >> 8) & 0xFF, b = p & 0xFF;
        n += b - g > 60 && r - g > 20;
      }
    return n;
  }
};

TEST_F(ScenePixels, CellsArePaintedAsTheSceneSays) {
  const Field field(small_scenario());
  ASSERT_EQ(field.pois()[0].risk, Risk::High);
  ASSERT_EQ(field.pois()[1].risk, Risk::Moderate);
  ASSERT_EQ(field.pois()[2].risk, Risk::Low);
  const auto [image, v] = render_figure(episode_figure(field, {}, ""));
  ASSERT_EQ(image.width, 900);
  ASSERT_GE(v.cell, 60);
  EXPECT_TRUE(testing::near_color(at(image, v, {3, 1}, 0.5f, 0.5f), palette::kFlameCore));
  EXPECT_TRUE(testing::near_color(at(image, v, {3, 1}, 0.1f, 0.1f), palette::kFire));
  EXPECT_TRUE(testing::near_color(at(image, v, {5, 4}, 0.5f, 0.5f), palette::kObstacle));
  EXPECT_TRUE(testing::near_color(at(image, v, {3, 2}, 0.5f, 0.5f), palette::kHighRisk));
  EXPECT_TRUE(testing::near_color(at(image, v, {1, 1}, 0.5f, 0.5f), palette::kModerateRisk));
  EXPECT_TRUE(testing::near_color(at(image, v, {0, 4}, 0.5f, 0.5f), palette::kLowRisk));
  EXPECT_TRUE(testing::near_color(at(image, v, {2, 3}, 0.5f, 0.5f), palette::kPaper));
  // The base's pad between the ring and the H (the UAV stands on the base before a flight,
  // at its centre: look beside the UAV's arms, inside the pad's corner).
  EXPECT_TRUE(testing::near_color(at(image, v, {0, 0}, 0.5f, 0.06f), palette::kBase));
}

TEST_F(ScenePixels, TrajectoryMarksThePathCollisionsAndRescues) {
  const Field field(small_scenario());
  const auto [image, v] = render_figure(episode_figure(field, replay(field, small_flight()), "hand"));
  // The base after landing: no UAV on it; its pad shows between the ring and the H.
  EXPECT_TRUE(testing::near_color(at(image, v, {0, 0}, 0.5f, 0.22f), palette::kBase));
  // The LR PoI was rescued: its colour beside the step number, and the black ring around it.
  EXPECT_TRUE(testing::near_color(at(image, v, {0, 4}, 0.25f, 0.5f), palette::kLowRisk));
  EXPECT_TRUE(testing::near_color(at(image, v, {0, 4}, 0.5f, 0.5f - 0.405f), palette::kRescuedRing, 12));
  // Unvisited PoIs keep a plain disc.
  EXPECT_TRUE(testing::near_color(at(image, v, {3, 2}, 0.5f, 0.5f), palette::kHighRisk));
  // The collision's cross on the border between (3, 0) and the fire at (3, 1).
  EXPECT_TRUE(testing::near_color(at(image, v, {3, 0}, 0.5f, 1.0f), palette::kCollision, 12));

  // Path-coloured (violet) pixels in cells the UAV crossed, none in a cell it never entered.
  for (Cell c : {Cell{1, 0}, Cell{2, 0}, Cell{0, 2}, Cell{0, 3}})
    EXPECT_GT(violet_pixels(image, v, c), 50) << to_string(c);
  for (Cell c : {Cell{2, 3}, Cell{4, 3}, Cell{4, 1}}) EXPECT_EQ(violet_pixels(image, v, c), 0) << to_string(c);
}

TEST_F(ScenePixels, EmptyAndPaintedFieldsDifferExactlyInThePaintedCells) {
  Scenario empty = small_scenario();
  empty.fires.clear();
  empty.obstacles.clear();
  empty.pois.clear();
  const Scenario painted = small_scenario();
  const Field empty_field(empty), painted_field(painted);
  // The same field rectangle for both: the scene alone, without title or legend.
  const int w = 700, h = 600;
  const FieldView view = fit_field(ImVec2(20, 20), ImVec2(w - 20, h - 20), 6, 5);
  const auto draw = [&](const Field& f, const std::string& name) {
    OffscreenRenderer renderer(w, h);
    const Scene scene = episode_scene(f, {});
    write_png_file(path(name), renderer.render([&](ImDrawList* dl, ImVec2, const Fonts& fonts) {
      draw_scene(dl, view, scene, fonts);
    }));
    return testing::load_png(path(name));
  };
  const Image a = draw(empty_field, "empty.png"), b = draw(painted_field, "painted.png");
  ASSERT_EQ(a.width, w);
  ASSERT_EQ(b.width, w);
  std::vector<Cell> painted_cells = painted.fires;
  painted_cells.insert(painted_cells.end(), painted.obstacles.begin(), painted.obstacles.end());
  painted_cells.insert(painted_cells.end(), painted.pois.begin(), painted.pois.end());
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 6; ++x) {
      const Cell c{x, y};
      int differing = 0;
      for (int py = static_cast<int>(view.corner(c).y); py < static_cast<int>(view.corner(c).y + view.cell); ++py)
        for (int px = static_cast<int>(view.corner(c).x); px < static_cast<int>(view.corner(c).x + view.cell); ++px)
          differing += a.rgb(px, py) != b.rgb(px, py);
      const bool expected = std::find(painted_cells.begin(), painted_cells.end(), c) != painted_cells.end();
      if (expected)
        EXPECT_GT(differing, 0.1 * view.cell * view.cell) << to_string(c);
      else
        EXPECT_EQ(differing, 0) << to_string(c);
    }
  // Outside the field nothing differs either.
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) {
      const bool inside =
          px >= view.origin.x - 2 && py >= view.origin.y - 2 && px < view.max().x + 2 && py < view.max().y + 2;
      if (!inside) {
        ASSERT_EQ(a.rgb(px, py), b.rgb(px, py)) << px << "," << py;
      }
    }
}

TEST_F(ScenePixels, OverlayShowsValueHeatAndGreedyArrows) {
  const Field field(small_scenario());
  Scene scene = episode_scene(field, {});
  CellOverlay overlay;
  overlay.greedy.assign(field.cell_count(), Action::East);
  overlay.value.assign(field.cell_count(), 0.0);
  overlay.value[field.index({4, 3})] = 10.0;  // the highest value
  scene.overlay = overlay;
  const int w = 700, h = 600;
  const FieldView view = fit_field(ImVec2(20, 20), ImVec2(w - 20, h - 20), 6, 5);
  OffscreenRenderer renderer(w, h);
  write_png_file(path("overlay.png"), renderer.render([&](ImDrawList* dl, ImVec2, const Fonts& fonts) {
    draw_scene(dl, view, scene, fonts);
  }));
  const Image image = testing::load_png(path("overlay.png"));
  const auto at = [&](Cell c, float fx, float fy) {
    const ImVec2 p = view.at(c, fx, fy);
    return image.rgb(static_cast<int>(p.x), static_cast<int>(p.y));
  };
  EXPECT_TRUE(testing::near_color(at({4, 3}, 0.1f, 0.1f), palette::kValueHigh));
  EXPECT_TRUE(testing::near_color(at({2, 3}, 0.1f, 0.1f), palette::kValueLow));
  // The arrow's shaft through the centre of a free cell, pointing east: its head right of the centre.
  EXPECT_TRUE(testing::near_color(at({2, 3}, 0.5f, 0.5f), palette::kArrow, 10));
  EXPECT_TRUE(testing::near_color(at({2, 3}, 0.72f, 0.5f), palette::kArrow, 10));
  EXPECT_TRUE(testing::near_color(at({2, 3}, 0.5f, 0.35f), palette::kValueLow));
}

// "B.PF" / "....", the fire spreading every step with p_burn 1: the tick after step 1 ignites
// (2, 0), (2, 1) and (3, 1) and the PoI on (2, 0) is lost; then (1, *) on tick 2, (0, 1) on tick 3.
TEST_F(ScenePixels, ADynamicFieldShowsTheFireAndTheLostPoiOfTheStepShown) {
  Scenario s;
  s.name = "spreading";
  s.width = 4;
  s.height = 2;
  s.fires = {{3, 0}};
  s.pois = {{2, 0}};
  s.dynamics = Dynamics{1, 1.0, Wind::E, 0.0, 7, false};
  const Field field(s);
  const EpisodeRecord flight = replay(field, std::vector<Action>{Action::East, Action::Land});
  {
    const auto [image, v] = render_figure(episode_frame(field, flight, "hand", 0));
    EXPECT_TRUE(testing::near_color(at(image, v, {2, 0}, 0.5f, 0.5f), palette::kHighRisk));
    EXPECT_TRUE(testing::near_color(at(image, v, {2, 1}, 0.1f, 0.1f), palette::kPaper));
  }
  {
    const auto [image, v] = render_figure(episode_frame(field, flight, "hand", 1));
    EXPECT_TRUE(testing::near_color(at(image, v, {2, 0}, 0.5f, 0.36f), palette::kLostPoi));  // off its cross
    EXPECT_TRUE(testing::near_color(at(image, v, {2, 0}, 0.1f, 0.1f), palette::kFire));
    EXPECT_TRUE(testing::near_color(at(image, v, {2, 1}, 0.1f, 0.1f), palette::kFire));
    EXPECT_TRUE(testing::near_color(at(image, v, {1, 1}, 0.1f, 0.1f), palette::kPaper));
  }
  // The arrival-time overlay on the start: (3, 1) catches fire first (after step 1), (1, 1) halfway
  // (after step 2), (0, 1) last (after step 3).
  SceneFigure arrival = episode_figure(field, {}, "");
  arrival.scene.arrival = true;
  const auto [image, v] = render_figure(arrival);
  EXPECT_TRUE(
      testing::near_color(at(image, v, {1, 1}, 0.9f, 0.9f), mix(palette::kArrivalSoon, palette::kArrivalLate, 0.5f)));
  EXPECT_TRUE(testing::near_color(at(image, v, {3, 1}, 0.9f, 0.9f), palette::kArrivalSoon));
  EXPECT_TRUE(testing::near_color(at(image, v, {0, 1}, 0.9f, 0.9f), palette::kArrivalLate));
}

// A frame of that flight describes its own step: the PoI's class and loss then, and the path so
// far (the legend once gave the last step's counts on every frame), in the room of the whole
// episode's legend, so that the field stays put.
TEST_F(ScenePixels, AFramesLegendDescribesItsStep) {
  Scenario s;
  s.name = "spreading";
  s.width = 4;
  s.height = 2;
  s.fires = {{3, 0}};
  s.pois = {{2, 0}};
  s.dynamics = Dynamics{1, 1.0, Wind::E, 0.0, 7, false};
  const Field field(s);
  const EpisodeRecord flight = replay(field, std::vector<Action>{Action::East, Action::Land});
  const auto legend_of = [&](int step) {
    std::string texts;
    for (const LegendItem& item : episode_frame(field, flight, "hand", step).legend) texts += item.label + "; ";
    return texts;
  };
  EXPECT_NE(legend_of(0).find("HR PoI (1)"), std::string::npos) << legend_of(0);
  EXPECT_EQ(legend_of(0).find("Lost"), std::string::npos) << legend_of(0);
  EXPECT_EQ(legend_of(0).find("Path"), std::string::npos) << legend_of(0);
  EXPECT_NE(legend_of(1).find("Lost to the fire (1)"), std::string::npos) << legend_of(1);
  EXPECT_EQ(legend_of(1).find("HR PoI"), std::string::npos) << legend_of(1);
  EXPECT_NE(legend_of(1).find("Path, step 0 \u2192 1"), std::string::npos) << legend_of(1);
  const OffscreenRenderer renderer(160, 300);
  const auto field_top = [&](int step) {
    return layout_scene_figure({0, 0}, {160, 300}, episode_frame(field, flight, "hand", step), renderer.fonts())
        .field.origin.y;
  };
  EXPECT_EQ(field_top(0), field_top(2));
}

// A forecast as plain numbers on the spreading 4x2 field at its start: (2, 1) sure to burn,
// (1, 1) in half the members, (0, 1) in none, the fire source (3, 0) burning now; the PoI on
// (2, 0) lost in a quarter of them. Drawn on the same rectangle as the field without it.
TEST_F(ScenePixels, AForecastTintsCellsByTheirChanceAndLeavesTheRestAsTheyWere) {
  Scenario s;
  s.name = "spreading";
  s.width = 4;
  s.height = 2;
  s.fires = {{3, 0}};
  s.pois = {{2, 0}};
  s.dynamics = Dynamics{1, 1.0, Wind::E, 0.0, 7, false};
  const Field field(s);
  FireChances chances;
  chances.ticks = 2;
  chances.members = 100;
  chances.burning.assign(field.cell_count(), 0.0);
  chances.burning[field.index({3, 0})] = 1;
  chances.burning[field.index({2, 1})] = 1;
  chances.burning[field.index({1, 1})] = 0.5;
  chances.lost = {0.25};
  const int w = 800, h = 440;
  const FieldView view = fit_field(ImVec2(0, 0), ImVec2(w, h), 4, 2);
  ASSERT_GE(view.cell, 150);
  const auto draw = [&](const Scene& scene, const std::string& name) {
    OffscreenRenderer renderer(w, h);
    write_png_file(path(name), renderer.render([&](ImDrawList* dl, ImVec2, const Fonts& fonts) {
      draw_scene(dl, view, scene, fonts);
    }));
    return testing::load_png(path(name));
  };
  Scene scene = episode_scene(field, {});
  const Image plain = draw(scene, "plain.png");
  scene.forecast = chances;
  const Image forecast = draw(scene, "forecast.png");
  const auto same_cell = [&](Cell c) {
    for (int y = static_cast<int>(view.corner(c).y); y < static_cast<int>(view.corner(c).y + view.cell); ++y)
      for (int x = static_cast<int>(view.corner(c).x); x < static_cast<int>(view.corner(c).x + view.cell); ++x)
        if (plain.rgb(x, y) != forecast.rgb(x, y)) return false;
    return true;
  };
  // No member burns (0, 1) and (0, 0); the fire source burns now and is drawn as fire.
  EXPECT_TRUE(same_cell({0, 1}));
  EXPECT_TRUE(same_cell({0, 0}));
  EXPECT_TRUE(same_cell({3, 0}));
  const auto at_view = [&](const Image& image, Cell c, float fx, float fy) { return at(image, view, c, fx, fy); };
  EXPECT_TRUE(testing::near_color(at_view(forecast, {2, 1}, 0.5f, 0.5f), palette::kForecastFire));
  EXPECT_TRUE(
      testing::near_color(at_view(forecast, {1, 1}, 0.5f, 0.5f), mix(palette::kPaper, palette::kForecastFire, 0.5f)));
  // The PoI's ring: deep red from twelve to three o'clock (at one and two here), the white track
  // on from there; its disc keeps its class's colour beside the per cent.
  EXPECT_TRUE(testing::near_color(at_view(forecast, {2, 0}, 0.70f, 0.154f), palette::kForecastFire, 12));
  EXPECT_TRUE(testing::near_color(at_view(forecast, {2, 0}, 0.846f, 0.30f), palette::kForecastFire, 12));
  EXPECT_TRUE(testing::near_color(at_view(forecast, {2, 0}, 0.10f, 0.5f), palette::kPaper));
  EXPECT_TRUE(testing::near_color(at_view(forecast, {2, 0}, 0.5f, 0.90f), palette::kPaper));
  EXPECT_TRUE(testing::near_color(at_view(forecast, {2, 0}, 0.25f, 0.5f), palette::kHighRisk));
}

// The legend says what the tint and the ring mean, over how many ticks; a PoI no longer waiting
// (NaN) gets no ring and, with none waiting, no ring in the legend.
TEST_F(ScenePixels, AForecastsLegendSaysTheScaleAndTheHorizon) {
  Scenario s;
  s.name = "spreading";
  s.width = 4;
  s.height = 2;
  s.fires = {{3, 0}};
  s.pois = {{2, 0}};
  s.dynamics = Dynamics{2, 1.0, Wind::E, 0.0, 7, false};
  const Field field(s);
  Scene scene = episode_scene(field, {});
  scene.forecast = FireChances{5, 300, std::vector<double>(field.cell_count(), 0.0), {0.5}};
  std::string texts;
  for (const LegendItem& item : scene_legend(scene)) texts += item.label + "; ";
  EXPECT_NE(texts.find("Chance of fire within 5 ticks (10 steps): clear 0 \u2192 deep red 1"), std::string::npos)
      << texts;
  EXPECT_NE(texts.find("Chance a PoI is lost by then (ring, %; 300 members)"), std::string::npos) << texts;
  scene.forecast->lost = {std::nan("")};
  texts.clear();
  for (const LegendItem& item : scene_legend(scene)) texts += item.label + "; ";
  EXPECT_EQ(texts.find("lost by then"), std::string::npos) << texts;
}

}  // namespace
}  // namespace farlab
