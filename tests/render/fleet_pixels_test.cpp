// A fleet's episode on the field (SPEC section 10): each UAV's path in its own colours, every UAV
// at the joint step shown (landed ones on the base, a lost one struck through), and a fleet of
// one drawn exactly as the lone UAV's record of the same flight.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/png_file.h"
#include "render/scene_figure.h"
#include "sim/field.h"
#include "sim/fleet_record.h"
#include "tests/render/render_test_support.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

using namespace render;
constexpr Action N = Action::North, E = Action::East, S = Action::South, W = Action::West, L = Action::Land;

JointAction joint(std::initializer_list<Action> actions) {
  JointAction j{};
  std::copy(actions.begin(), actions.end(), j.begin());
  return j;
}

Scenario with_fleet(Scenario s, int k) {
  s.fleet = k;
  return s;
}

class FleetPixels : public testing::TempFolderTest {
 protected:
  // Renders a figure to a PNG, reads it back and returns it with the field's place in it.
  std::pair<Image, FieldView> render_figure(const SceneFigure& figure, const std::string& name, int w = 900,
                                            int h = 900) {
    OffscreenRenderer renderer(w, h);
    EXPECT_TRUE(renderer.fonts().true_type) << renderer.font_warning();
    const FieldView view = layout_scene_figure(ImVec2(0, 0), ImVec2(w, h), figure, renderer.fonts()).field;
    write_png_file(path(name), render_scene_figure(renderer, figure));
    return {testing::load_png(path(name)), view};
  }

  static std::uint32_t at(const Image& image, const FieldView& v, Cell c, float fx, float fy) {
    const ImVec2 p = v.at(c, fx, fy);
    return image.rgb(static_cast<int>(p.x), static_cast<int>(p.y));
  }

  // The pixels of cell c in UAV u's path colours, light to dark, anti-aliased edges aside.
  static int path_pixels(const Image& image, const FieldView& v, Cell c, int uav) {
    std::vector<Rgb> ramp;
    for (int i = 0; i <= 64; ++i) ramp.push_back(path_color(i / 64.0f, uav));
    int n = 0;
    for (int y = static_cast<int>(v.corner(c).y); y < static_cast<int>(v.corner(c).y + v.cell); ++y)
      for (int x = static_cast<int>(v.corner(c).x); x < static_cast<int>(v.corner(c).x + v.cell); ++x) {
        const std::uint32_t p = image.rgb(x, y);
        n += std::any_of(ramp.begin(), ramp.end(), [&](Rgb r) { return testing::near_color(p, r, 3); });
      }
    return n;
  }
};

// UAV 0 along the top row and back, UAV 1 down the left column and back, both land.
TEST_F(FleetPixels, EachUavsPathIsInItsOwnColours) {
  const Field field(with_fleet(testing::ascii_field({"B...P.", "......", "......", "......", "P....."}), 2));
  std::vector<JointAction> flight;
  for (int i = 0; i < 4; ++i) flight.push_back(joint({E, S}));
  for (int i = 0; i < 4; ++i) flight.push_back(joint({W, N}));
  flight.push_back(joint({L, L}));
  const FleetRecord record = replay_fleet(field, flight);
  ASSERT_EQ(record.metrics.landed, 2);
  ASSERT_NE(path_color(0.5f, 0), path_color(0.5f, 1));
  const auto [image, v] = render_figure(fleet_figure(field, record, "hand"), "two.png");
  ASSERT_GE(v.cell, 60);
  for (Cell c : {Cell{1, 0}, Cell{2, 0}, Cell{3, 0}}) {
    EXPECT_GT(path_pixels(image, v, c, 0), 50) << to_string(c);
    EXPECT_EQ(path_pixels(image, v, c, 1), 0) << to_string(c);
  }
  for (Cell c : {Cell{0, 1}, Cell{0, 2}, Cell{0, 3}}) {
    EXPECT_GT(path_pixels(image, v, c, 1), 50) << to_string(c);
    EXPECT_EQ(path_pixels(image, v, c, 0), 0) << to_string(c);
  }
  for (int u = 0; u < 2; ++u) EXPECT_EQ(path_pixels(image, v, {3, 3}, u), 0) << "a cell neither flew over";

  // The legend names each UAV by its number, 0-based as the trajectory files order them.
  std::vector<std::string> labels;
  for (const LegendItem& item : fleet_figure(field, record, "hand").legend)
    if (item.symbol == LegendSymbol::Path) labels.push_back(item.label + "/" + std::to_string(item.uav));
  EXPECT_EQ(labels, (std::vector<std::string>{"UAV 0/0", "UAV 1/1"}));
}

// 4x3, CE 3.5 steps' worth: UAV 0 lands at once, UAV 1 flies out and back and lands after three
// steps, UAV 2 flies on until its battery runs out in the fourth.
TEST_F(FleetPixels, TheStepViewShowsLandedUavsOnTheBaseAndALostOneStruckThrough) {
  Params p;
  p.CE = 3.5 * p.E_base;
  const Field field(with_fleet(testing::ascii_field({"B..P", "....", "...."}, p), 3));
  const FleetRecord record =
      replay_fleet(field, std::vector<JointAction>{joint({L, E, S}), joint({L, W, S}), joint({L, L, E}),
                                                   joint({L, L, E})});
  ASSERT_EQ(record.steps(), 4);
  ASSERT_EQ(record.final_state().uav(0).end, EpisodeEnd::Landed);
  ASSERT_EQ(record.final_state().uav(1).end, EpisodeEnd::Landed);
  ASSERT_EQ(record.final_state().uav(2).end, EpisodeEnd::BatteryExhausted);
  const Cell lost = field.cell(record.final_state().uav(2).cell);

  const SceneFigure frame = fleet_frame(field, record, "hand", 4);
  ASSERT_EQ(frame.scene.flights.size(), 3u);
  EXPECT_EQ(frame.scene.flights[0].fate, UavFate::Landed);
  EXPECT_EQ(frame.scene.flights[1].fate, UavFate::Landed);
  EXPECT_EQ(frame.scene.flights[2].fate, UavFate::Lost);
  EXPECT_EQ(frame.scene.flights[0].uav, field.scenario().base);
  EXPECT_EQ(frame.scene.flights[1].uav, field.scenario().base);
  EXPECT_EQ(frame.scene.flights[2].uav, lost);
  ASSERT_TRUE(frame.status);
  ASSERT_EQ(frame.status->uavs.size(), 3u);
  EXPECT_EQ(frame.status->uavs[2].fate, UavFate::Lost);
  {
    const auto [image, v] = render_figure(frame, "step4.png");
    // Two markers share the base, side by side, each hub in its UAV's body colour.
    EXPECT_TRUE(testing::near_color(at(image, v, field.scenario().base, 0.25f, 0.5f), kUavColors[0].body, 12));
    EXPECT_TRUE(testing::near_color(at(image, v, field.scenario().base, 0.75f, 0.5f), kUavColors[1].body, 12));
    // The lost UAV's cross over its hub.
    EXPECT_TRUE(testing::near_color(at(image, v, lost, 0.5f, 0.5f), palette::kInk, 12));
  }
  {
    // The step before: UAV 2 in flight, its hub in its own colour, not struck through.
    const SceneFigure before = fleet_frame(field, record, "hand", 3);
    EXPECT_EQ(before.scene.flights[2].fate, UavFate::Flying);
    const Cell flying = *before.scene.flights[2].uav;
    const auto [image, v] = render_figure(before, "step3.png");
    EXPECT_TRUE(testing::near_color(at(image, v, flying, 0.5f, 0.5f), kUavColors[2].body, 12));
  }

  // The whole flight: the landed UAVs left out as the lone UAV is, the lost one kept.
  const SceneFigure figure = fleet_figure(field, record, "hand");
  EXPECT_FALSE(figure.scene.flights[0].uav);
  EXPECT_FALSE(figure.scene.flights[1].uav);
  EXPECT_EQ(figure.scene.flights[2].uav, lost);
  EXPECT_NE(figure.subtitle.find("2 of 3 UAVs landed \u00b7 1 lost"), std::string::npos) << figure.subtitle;
  std::string labels;
  for (const LegendItem& item : figure.legend) labels += item.label + "; ";
  EXPECT_NE(labels.find("UAV 2; Lost UAV"), std::string::npos) << labels;
}

// The 6x5 field of the scene tests and its 16-step flight, with a collision, a rescue and a
// landing: flown by a fleet of one, every picture is the lone UAV's to the byte.
TEST_F(FleetPixels, AFleetOfOneIsDrawnAsTheLoneUav) {
  const Scenario s = testing::small_scenario();
  const std::vector<Action> actions = testing::small_flight();
  const Field field(s);
  const EpisodeRecord lone = replay(field, actions);
  std::vector<JointAction> joints;
  for (Action a : actions) joints.push_back(joint({a}));
  const FleetRecord fleet = replay_fleet(field, joints);
  ASSERT_EQ(fleet.steps(), 16);

  OffscreenRenderer renderer(640, 640);
  const auto pixels = [&](const SceneFigure& f) { return render_scene_figure(renderer, f).rgba; };
  EXPECT_EQ(pixels(fleet_figure(field, fleet, "hand")), pixels(episode_figure(field, lone, "hand")));
  for (int step : {0, 4, 16})
    EXPECT_EQ(pixels(fleet_frame(field, fleet, "hand", step)), pixels(episode_frame(field, lone, "hand", step)))
        << "step " << step;
  EXPECT_EQ(pixels(fleet_figure(field, {}, "")), pixels(episode_figure(field, {}, ""))) << "the field alone";
}

}  // namespace
}  // namespace farlab
