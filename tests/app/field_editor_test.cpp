#include "app/field_editor.h"

#include <gtest/gtest.h>

#include "../sim/ascii_field.h"
#include "sim/field.h"

namespace farlab::app {
namespace {

using farlab::testing::ascii_field;

FieldEditor small_editor() {
  return FieldEditor(ascii_field({
      "B...",
      "....",
      "..P.",
  }));
}

TEST(FieldEditor, TheFleetSizeIsOneUndoStepWithinOneToEight) {
  FieldEditor editor = small_editor();
  EXPECT_EQ(editor.scenario().fleet, 1);
  EXPECT_FALSE(editor.set_fleet(1)) << "no change";
  EXPECT_FALSE(editor.can_undo());
  EXPECT_TRUE(editor.set_fleet(3));
  EXPECT_EQ(editor.scenario().fleet, 3);
  EXPECT_TRUE(editor.set_fleet(20));
  EXPECT_EQ(editor.scenario().fleet, kMaxFleet);
  EXPECT_TRUE(editor.set_fleet(0));
  EXPECT_EQ(editor.scenario().fleet, 1);
  editor.undo();
  EXPECT_EQ(editor.scenario().fleet, kMaxFleet);
  editor.undo();
  EXPECT_EQ(editor.scenario().fleet, 3);
  EXPECT_EQ(Field(editor.scenario()).fleet_size(), 3);
}

TEST(FieldEditor, PaintingReplacesWhatACellHeld) {
  FieldEditor editor = small_editor();
  EXPECT_TRUE(editor.paint({2, 2}, Tool::Fire));
  EXPECT_EQ(content_at(editor.scenario(), {2, 2}), CellContent::Fire);
  EXPECT_TRUE(editor.scenario().pois.empty());
  EXPECT_TRUE(editor.paint({2, 2}, Tool::Obstacle));
  EXPECT_TRUE(editor.scenario().fires.empty());
  EXPECT_EQ(editor.scenario().obstacles, (std::vector<Cell>{{2, 2}}));
  EXPECT_FALSE(editor.paint({2, 2}, Tool::Obstacle)) << "painting the same thing again is no change";
  EXPECT_TRUE(editor.paint({2, 2}, Tool::Erase));
  EXPECT_EQ(content_at(editor.scenario(), {2, 2}), CellContent::Free);
}

TEST(FieldEditor, TheBaseIsMovedNotPaintedOver) {
  FieldEditor editor = small_editor();
  EXPECT_FALSE(editor.paint({0, 0}, Tool::Fire));
  EXPECT_FALSE(editor.paint({0, 0}, Tool::Erase));
  EXPECT_EQ(editor.scenario().base, (Cell{0, 0}));
  EXPECT_TRUE(editor.paint({2, 2}, Tool::Base)) << "onto the PoI";
  EXPECT_EQ(editor.scenario().base, (Cell{2, 2}));
  EXPECT_TRUE(editor.scenario().pois.empty());
  EXPECT_EQ(content_at(editor.scenario(), {0, 0}), CellContent::Free);
}

TEST(FieldEditor, CellsOutsideTheFieldAreIgnored) {
  FieldEditor editor = small_editor();
  const std::uint64_t revision = editor.revision();
  EXPECT_FALSE(editor.paint({4, 0}, Tool::Fire));
  EXPECT_FALSE(editor.paint({0, -1}, Tool::Fire));
  EXPECT_EQ(editor.revision(), revision);
  EXPECT_FALSE(editor.can_undo());
}

TEST(FieldEditor, OneStrokeIsOneUndoStep) {
  FieldEditor editor = small_editor();
  const Scenario original = editor.scenario();
  editor.paint({1, 0}, Tool::Fire);
  editor.paint({2, 0}, Tool::Fire);
  editor.paint({3, 0}, Tool::Fire);
  editor.end_stroke();
  const Scenario three_fires = editor.scenario();
  editor.paint({0, 1}, Tool::Obstacle);
  editor.end_stroke();

  editor.undo();
  EXPECT_EQ(editor.scenario(), three_fires);
  editor.undo();
  EXPECT_EQ(editor.scenario(), original);
  EXPECT_FALSE(editor.can_undo());
  editor.redo();
  EXPECT_EQ(editor.scenario(), three_fires);
  EXPECT_TRUE(editor.can_redo());
}

TEST(FieldEditor, PaintingAfterUndoDropsTheRedoHistory) {
  FieldEditor editor = small_editor();
  editor.paint({1, 0}, Tool::Fire);
  editor.end_stroke();
  editor.undo();
  EXPECT_TRUE(editor.can_redo());
  editor.paint({1, 1}, Tool::Obstacle);
  EXPECT_FALSE(editor.can_redo());
}

TEST(FieldEditor, ReplacingAndParametersAreUndoable) {
  FieldEditor editor = small_editor();
  const Scenario original = editor.scenario();
  Params params = original.params;
  params.CE = 3;
  editor.set_params(params);
  EXPECT_EQ(editor.scenario().params.CE, 3);
  editor.replace(ascii_field({"B.", ".P"}));
  EXPECT_EQ(editor.scenario().width, 2);
  editor.undo();
  EXPECT_EQ(editor.scenario().params.CE, 3);
  editor.undo();
  EXPECT_EQ(editor.scenario(), original);
}

TEST(FieldEditor, ResetStartsANewHistory) {
  FieldEditor editor = small_editor();
  editor.paint({1, 0}, Tool::Fire);
  editor.end_stroke();
  const std::uint64_t revision = editor.revision();
  editor.reset(ascii_field({"B.", ".P"}));
  EXPECT_GT(editor.revision(), revision) << "the window must rebuild its field";
  EXPECT_FALSE(editor.can_undo());
  EXPECT_FALSE(editor.can_redo());
  EXPECT_EQ(editor.scenario().width, 2);
}

TEST(FieldEditor, EveryChangeBumpsTheRevision) {
  FieldEditor editor = small_editor();
  std::uint64_t last = editor.revision();
  const auto bumped = [&] {
    const bool b = editor.revision() > last;
    last = editor.revision();
    return b;
  };
  editor.paint({1, 0}, Tool::Fire);
  EXPECT_TRUE(bumped());
  editor.end_stroke();
  editor.undo();
  EXPECT_TRUE(bumped());
  editor.redo();
  EXPECT_TRUE(bumped());
  editor.set_name("mine");
  EXPECT_TRUE(bumped());
  EXPECT_EQ(editor.scenario().name, "mine");
}

TEST(FieldEditor, TheCheckFollowsThePainting) {
  FieldEditor editor = small_editor();
  EXPECT_TRUE(editor.issues().empty());
  // Wall the PoI at (2, 2) in on its three open sides.
  editor.paint({1, 2}, Tool::Obstacle);
  editor.paint({2, 1}, Tool::Fire);
  EXPECT_TRUE(editor.issues().empty()) << "still reachable from (3, 2)";
  editor.paint({3, 2}, Tool::Obstacle);
  ASSERT_EQ(editor.issues().size(), 1u);
  EXPECT_EQ(editor.issues()[0].kind, FieldIssueKind::UnreachablePoi);
  EXPECT_EQ(editor.issues()[0].cells, (std::vector<Cell>{{2, 2}}));
  editor.end_stroke();
  editor.undo();
  EXPECT_TRUE(editor.issues().empty());
}

TEST(FieldEditor, PoisStopAtTheLimit) {
  Scenario wide;
  wide.width = 64;
  wide.height = 8;
  for (int i = 0; i < kMaxPois; ++i) wide.pois.push_back({1 + i % 63, i / 63});
  FieldEditor editor(wide);
  EXPECT_FALSE(editor.paint({1, 7}, Tool::Poi));
  EXPECT_TRUE(editor.paint({1, 0}, Tool::Fire)) << "a PoI painted over frees a place";
  EXPECT_TRUE(editor.paint({1, 7}, Tool::Poi));
}

TEST(FieldEditor, NoFlyCellsArePaintedLikeTheOthers) {
  FieldEditor editor = small_editor();
  EXPECT_TRUE(editor.paint({2, 2}, Tool::NoFly)) << "over the PoI";
  EXPECT_EQ(content_at(editor.scenario(), {2, 2}), CellContent::NoFly);
  EXPECT_TRUE(editor.scenario().pois.empty());
  EXPECT_EQ(editor.scenario().no_fly, (std::vector<Cell>{{2, 2}}));
  EXPECT_TRUE(editor.valid()) << "nothing else stands on the no-fly cell";
  EXPECT_FALSE(editor.paint({0, 0}, Tool::NoFly)) << "the base stays in the area";
  EXPECT_TRUE(editor.paint({2, 2}, Tool::Fire));
  EXPECT_TRUE(editor.scenario().no_fly.empty());
  EXPECT_TRUE(editor.paint({1, 1}, Tool::NoFly));
  EXPECT_TRUE(editor.paint({1, 1}, Tool::Erase));
  EXPECT_EQ(content_at(editor.scenario(), {1, 1}), CellContent::Free);
}

TEST(FieldEditor, NoFlyCellsWallingAPoiInAreFound) {
  FieldEditor editor = small_editor();
  editor.paint({1, 2}, Tool::NoFly);
  editor.paint({2, 1}, Tool::NoFly);
  editor.paint({3, 2}, Tool::NoFly);
  ASSERT_EQ(editor.issues().size(), 1u);
  EXPECT_EQ(editor.issues()[0].kind, FieldIssueKind::UnreachablePoi);
  EXPECT_EQ(editor.issues()[0].cells, (std::vector<Cell>{{2, 2}}));
}

TEST(FieldEditor, ADraggedDynamicsSliderIsOneUndoStep) {
  FieldEditor editor = small_editor();
  const Scenario original = editor.scenario();
  Dynamics d;
  EXPECT_TRUE(editor.set_dynamics(d));
  for (double p : {0.3, 0.4, 0.5}) {
    d.p_burn = p;
    EXPECT_TRUE(editor.set_dynamics(d));
  }
  EXPECT_FALSE(editor.set_dynamics(d)) << "the same dynamics again is no change";
  editor.end_stroke();
  ASSERT_TRUE(editor.scenario().dynamics);
  EXPECT_EQ(editor.scenario().dynamics->p_burn, 0.5);
  d.wind_to = Wind::SE;
  editor.set_dynamics(d);
  editor.end_stroke();
  editor.undo();
  EXPECT_EQ(editor.scenario().dynamics->wind_to, Wind::E);
  EXPECT_EQ(editor.scenario().dynamics->p_burn, 0.5);
  editor.undo();
  EXPECT_EQ(editor.scenario(), original) << "the whole drag went in one step";
  editor.redo();
  editor.set_dynamics(std::nullopt);
  EXPECT_FALSE(editor.scenario().dynamics) << "a static field again";
  EXPECT_FALSE(editor.can_redo());
}

TEST(Tool, NamesRoundTrip) {
  for (Tool tool : kTools) EXPECT_EQ(tool_from_string(to_string(tool)), tool);
  EXPECT_FALSE(tool_from_string("brush"));
}

}  // namespace
}  // namespace farlab::app
