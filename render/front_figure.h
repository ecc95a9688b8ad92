#pragma once

#include <imgui.h>

#include <optional>
#include <string>
#include <vector>

#include "render/fonts.h"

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

// The front as two 2-D projections, each with the third objective as colour: (a) EC across,
// CR up, coloured by hr_first; (b) hr_first across, EC up, coloured by CR (flights without an HR
// visit have no place there). Without the HR objective, panel (a) alone, uncoloured. Flights:
// a ring when on the front, a cross when dominated, each labelled.
void draw_front_figure(ImDrawList* dl, ImVec2 min, ImVec2 max, const FrontPoints& points, const Fonts& fonts,
                       bool background = true);

}  // namespace farlab::render
