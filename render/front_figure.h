#pragma once

#include <imgui.h>

#include <optional>
#include <string>
#include <vector>

#include "render/chart_axes.h"
#include "render/fonts.h"
#include "render/palette.h"

namespace farlab::render {

// A flight as a point of objective space (SPEC section 12), in plain numbers: render sees no
// planner. hr_first is none for a flight that visits no HR PoI.
struct ObjectiveValues {
  double coverage = 0;
  double energy = 0;
  std::optional<double> hr_first;
};

// A flight placed on the front, marked and labelled.
struct MarkedFlight {
  ObjectiveValues point;
  std::string label;
  bool on_front = false;
};

// What the front figure draws: the points of a field's front and the flights placed on it.
struct FrontPoints {
  std::string title;
  std::vector<ObjectiveValues> front;
  std::vector<MarkedFlight> flights;
  bool hr_objective = false;  // false: the front is over CR and EC, one panel
};

// The colour scale of the third objective: deep violet at its best end, amber at its worst (hues
// the risk classes do not use); grey for a point without it (no HR visit).
inline constexpr Rgb kFrontScaleBest = 0x3B0F70;
inline constexpr Rgb kFrontScaleWorst = 0xF2B134;
inline constexpr Rgb kFrontNoValue = 0xB4B4B4;

// The two 2-D projections: (a) EC across, CR up, coloured by hr_first; (b) hr_first across, EC up,
// coloured by CR (flights without an HR visit have no place on it).
enum class FrontProjection { CoverageEnergy, EnergyHrFirst };

struct FrontPanel {
  FrontProjection projection = FrontProjection::CoverageEnergy;
  ImVec2 min, max;  // the panel, title, axes and colour bar included
  PlotArea area;    // where the points are plotted
  bool coloured = false;
  double colour_lo = 0, colour_hi = 0;  // the colour scale's span
};

struct FrontLayout {
  float title_y = 0, key_y = 0;
  std::vector<FrontPanel> panels;  // (a), then (b) when the front has the HR objective
};

FrontLayout layout_front_figure(ImVec2 min, ImVec2 max, const FrontPoints& points, const Fonts& fonts);
// Where a front point or a flight's point is drawn on a panel; none if it has no place there.
std::optional<ImVec2> front_pixel(const FrontPanel& panel, const ObjectiveValues& point);
// The colour of a point on a panel (the third objective's scale).
Rgb front_colour(const FrontPanel& panel, const ObjectiveValues& point);
// The front point (index into points.front) drawn nearest to `at` within `radius` pixels on any
// panel, or -1: what a click picks.
int front_point_at(const FrontLayout& layout, const FrontPoints& points, ImVec2 at, float radius);

// Draws the figure: the title, a key, the panels with their colour bars, the front as dots and
// the flights as a ring (on the front) or a cross (dominated), each labelled.
void draw_front_figure(ImDrawList* dl, ImVec2 min, ImVec2 max, const FrontPoints& points, const Fonts& fonts,
                       bool background = true);

}  // namespace farlab::render
