#pragma once

#include <imgui.h>

#include <string_view>

#include "render/fonts.h"
#include "render/palette.h"
#include "sim/risk.h"

namespace farlab::render {

// The symbols of a scene, each drawn into a square of side `size` with top-left corner `min`,
// so that the legend draws the very marks the field shows.

void draw_fire(ImDrawList* dl, ImVec2 min, float size);
void draw_obstacle(ImDrawList* dl, ImVec2 min, float size);
void draw_base(ImDrawList* dl, ImVec2 min, float size);
// A no-fly cell: outside the area, pale grey with diagonal hatching.
void draw_no_fly(ImDrawList* dl, ImVec2 min, float size);
// A PoI of a risk class; a rescued one gets a ring and, inside, `label` (the step it was
// reached at) or a check mark when `label` is empty.
void draw_poi(ImDrawList* dl, ImVec2 min, float size, Risk risk, bool rescued, std::string_view label,
              const Fonts& fonts);
// A PoI lost to the fire: a charred disc, crossed.
void draw_lost_poi(ImDrawList* dl, ImVec2 min, float size);
// Round a waiting PoI's disc, the chance (0..1) a forecast gives that it is lost: a deep red arc
// of that share of a white ring, from twelve o'clock clockwise, and the chance in per cent
// inside the disc where it is large enough to read.
void draw_lost_chance(ImDrawList* dl, ImVec2 min, float size, double chance, const Fonts& fonts);
// A UAV, its frame and hub in `body` (a fleet's UAV: kUavColors[u].body).
void draw_uav(ImDrawList* dl, ImVec2 min, float size, Rgb body = palette::kUav);
// A UAV lost where it stands (its battery empty, or a crash that ended its flight): the UAV
// faded, struck through corner to corner.
void draw_lost_uav(ImDrawList* dl, ImVec2 min, float size, Rgb body = palette::kUav);
// A fleet's UAV's number on a disc of its path's dark colour over the marker's top-right rotor:
// the UAV is known by its number as well as by its colour.
void draw_uav_number(ImDrawList* dl, ImVec2 min, float size, int uav, const Fonts& fonts);
// A cross centred on `centre` (a cell's side): where the UAV hit fire or an obstacle.
void draw_collision(ImDrawList* dl, ImVec2 centre, float size);
// A filled arrowhead with its tip at `tip`, pointing along the unit vector `direction`.
void draw_arrowhead(ImDrawList* dl, ImVec2 tip, ImVec2 direction, float length, float width, ImU32 color);

}  // namespace farlab::render
