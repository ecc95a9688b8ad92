#pragma once

#include <imgui.h>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "render/field_view.h"
#include "render/fonts.h"
#include "render/frame_renderer.h"
#include "render/legend.h"
#include "render/scene.h"

namespace farlab::render {

// One UAV's gauge in a video frame's status line.
struct UavGauge {
  double battery = 1;  // En_T / CE after `step` steps
  UavFate fate = UavFate::Flying;
};

// A video frame's step counter and battery gauges: the lone UAV's, or one per UAV of a fleet.
struct PlaybackStatus {
  int step = 0;
  int steps = 0;
  std::vector<UavGauge> uavs{UavGauge{}};
  int rescued = 0;
  int pois = 0;
  std::optional<int> lost;  // PoIs lost to the fire so far, on a dynamic field
};

// A picture in the style of the paper's Figure 6: a title, a line of metrics, the scene with its
// grid, and a boxed legend below it; a video frame adds its status line.
struct SceneFigure {
  Scene scene;
  std::string title;
  std::string subtitle;
  std::vector<LegendItem> legend;
  // The legend whose room the layout keeps under the field, when it is not `legend`'s own: a
  // video's frames describe their own step and keep the room of the whole episode's, so that the
  // field stays put from frame to frame.
  std::vector<LegendItem> legend_room;
  std::optional<PlaybackStatus> status;
};

// Where the parts of a scene figure go inside [min, max].
struct SceneFigureLayout {
  FieldView field;
  float title_y = 0;     // top of the title line
  float subtitle_y = 0;  // top of the metrics line
  float status_y = 0;    // top of the status line (video frames)
  ImVec2 legend_min;
  ImVec2 legend_size;
};

SceneFigureLayout layout_scene_figure(ImVec2 min, ImVec2 max, const SceneFigure& figure, const Fonts& fonts);
// Draws the figure into [min, max], first painting it paper white unless `background` is false
// (a target cleared to white already: a full-frame quad is a large share of a software
// renderer's time).
void draw_scene_figure(ImDrawList* dl, ImVec2 min, ImVec2 max, const SceneFigure& figure, const Fonts& fonts,
                       bool background = true);
// The figure drawn over a whole frame of `renderer` (cleared to paper): what farlab-headless render
// writes and farlab.Env.render returns.
const Image& render_scene_figure(FrameRenderer& renderer, const SceneFigure& figure);

// The figure of a field and a whole recorded episode on it (an empty record: the field alone),
// titled with the scenario's name and the planner's, with CR, SR and EC. After a landing the UAV
// is left out, as it would hide the ends of the path on the base.
SceneFigure episode_figure(const Field& field, const EpisodeRecord& episode, std::string_view planner);
// Frame `step` (0 to the number of steps) of that episode's video: the path so far, the UAV
// where it is, the metrics so far, a step counter and a battery gauge.
SceneFigure episode_frame(const Field& field, const EpisodeRecord& episode, std::string_view planner, int step);
// The same of a fleet's episode (SPEC section 10): every UAV's path in its colours, the fleet's
// metrics, a legend entry per UAV, and in a frame a gauge per UAV. After its landing a UAV is
// left out of the figure; a lost one stays, struck through. A fleet of one draws as the lone UAV.
SceneFigure fleet_figure(const Field& field, const FleetRecord& episode, std::string_view planner);
SceneFigure fleet_frame(const Field& field, const FleetRecord& episode, std::string_view planner, int step);

}  // namespace farlab::render
