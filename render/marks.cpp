#include "render/marks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "render/palette.h"
#include "render/portable_shapes.h"
#include "render/text.h"
#include "sim/portable_math.h"

namespace farlab::render {

namespace {

// Text smaller than this is left out: it would not read.
constexpr float kSmallestLabelPx = 7;

ImVec2 point(ImVec2 min, float size, float fx, float fy) { return {min.x + fx * size, min.y + fy * size}; }

// A teardrop: a circle of radius r at (cx, cy) (fractions of the square) drawn up to a tip
// at height tip_y.
void add_teardrop(ImDrawList* dl, ImVec2 min, float size, float cx, float cy, float r, float tip_y, ImU32 color) {
  const float d = cy - tip_y;
  const float a = portable::asin(r / d);  // tangent points from the tip
  std::vector<ImVec2> outline = {point(min, size, cx, tip_y)};
  append_arc(outline, point(min, size, cx, cy), r * size, -a, std::numbers::pi_v<float> + a, 24);
  add_convex_filled(dl, outline, color);
}

}  // namespace

void draw_fire(ImDrawList* dl, ImVec2 min, float size) {
  dl->AddRectFilled(min, point(min, size, 1, 1), im(palette::kFire));
  add_teardrop(dl, min, size, 0.5f, 0.60f, 0.25f, 0.10f, im(palette::kFlame));
  // The core covers the cell's centre, the colour a test finds there.
  add_teardrop(dl, min, size, 0.5f, 0.66f, 0.13f, 0.33f, im(palette::kFlameCore));
}

void draw_obstacle(ImDrawList* dl, ImVec2 min, float size) {
  dl->AddRectFilled(min, point(min, size, 1, 1), im(palette::kObstacle));
}

void draw_base(ImDrawList* dl, ImVec2 min, float size) {
  dl->AddRectFilled(min, point(min, size, 1, 1), im(palette::kBase));
  const ImU32 ink = im(palette::kBaseMark);
  // A helipad: a ring and an H, drawn as shapes so no font is needed.
  add_circle(dl, point(min, size, 0.5f, 0.5f), 0.36f * size, ink, 48, std::max(1.5f, 0.055f * size));
  dl->AddRectFilled(point(min, size, 0.36f, 0.32f), point(min, size, 0.43f, 0.68f), ink);
  dl->AddRectFilled(point(min, size, 0.57f, 0.32f), point(min, size, 0.64f, 0.68f), ink);
  dl->AddRectFilled(point(min, size, 0.43f, 0.465f), point(min, size, 0.57f, 0.535f), ink);
}

void draw_no_fly(ImDrawList* dl, ImVec2 min, float size) {
  dl->AddRectFilled(min, point(min, size, 1, 1), im(palette::kNoFly));
  // Lines x + y = k / 4 of the square, each cut to the square's edges, so neighbours join up.
  const ImU32 hatch = im(palette::kNoFlyHatch);
  const float t = std::max(1.0f, 0.05f * size);
  for (int k = 1; k < 8; ++k) {
    const float s = 0.25f * k;
    add_line(dl, point(min, size, std::max(0.0f, s - 1), std::min(1.0f, s)),
             point(min, size, std::min(1.0f, s), std::max(0.0f, s - 1)), hatch, t);
  }
}

void draw_poi(ImDrawList* dl, ImVec2 min, float size, Risk risk, bool rescued, std::string_view label,
              const Fonts& fonts) {
  const ImVec2 c = point(min, size, 0.5f, 0.5f);
  const Rgb color = risk_color(risk);
  if (rescued) add_circle(dl, c, 0.405f * size, im(palette::kRescuedRing), 48, std::max(1.5f, 0.05f * size));
  add_circle_filled(dl, c, 0.30f * size, im(color), 48);
  // A darker rim keeps the disc's edge crisp in print against any neighbour.
  add_circle(dl, c, 0.30f * size, im(mix(color, 0x000000, 0.35f)), 48, std::max(1.0f, 0.025f * size));
  if (!rescued) return;
  const ImU32 white = im(0xFFFFFF);
  // The number fits the disc: shrink the strong font for long labels or small cells, and drop
  // it for the check mark where it would shrink below legibility (large fields).
  Fonts fit = fonts;
  const float room = 0.50f * size;
  float px = std::min(fonts.px(TextRole::Strong), 0.36f * size);
  if (!label.empty()) {
    fit.size[static_cast<int>(TextRole::Strong)] = px;
    const float width = text_size(fit, TextRole::Strong, label).x;
    if (width > room) px *= room / width;
  }
  if (label.empty() || px < kSmallestLabelPx) {
    const std::array<ImVec2, 3> check = {point(min, size, 0.37f, 0.51f), point(min, size, 0.46f, 0.60f),
                                         point(min, size, 0.64f, 0.40f)};
    add_polyline(dl, check, white, false, std::max(1.5f, 0.07f * size));
    return;
  }
  fit.size[static_cast<int>(TextRole::Strong)] = px;
  draw_text(dl, fit, TextRole::Strong, c, white, label, Align::Centre, Align::Centre);
}

void draw_lost_poi(ImDrawList* dl, ImVec2 min, float size) {
  const ImVec2 c = point(min, size, 0.5f, 0.5f);
  add_circle_filled(dl, c, 0.30f * size, im(palette::kLostPoi), 48);
  add_circle(dl, c, 0.30f * size, im(0xFFFFFF), 48, std::max(1.0f, 0.03f * size));
  const ImU32 ash = im(0xD8D0C8);
  const float t = std::max(1.5f, 0.06f * size);
  add_line(dl, point(min, size, 0.38f, 0.38f), point(min, size, 0.62f, 0.62f), ash, t);
  add_line(dl, point(min, size, 0.62f, 0.38f), point(min, size, 0.38f, 0.62f), ash, t);
}

void draw_lost_chance(ImDrawList* dl, ImVec2 min, float size, double chance, const Fonts& fonts) {
  const ImVec2 c = point(min, size, 0.5f, 0.5f);
  const float r = 0.40f * size;
  const float t = std::max(1.5f, 0.07f * size);
  // The white ring is wider than the arc, so the arc keeps an edge on the deep red of a cell
  // sure to burn.
  add_circle(dl, c, r, im(0xFFFFFF), 48, t + std::max(2.0f, 0.05f * size));
  const float share = std::clamp(static_cast<float>(chance), 0.0f, 1.0f);
  if (share >= 1) {
    add_circle(dl, c, r, im(palette::kForecastFire), 48, t);
  } else if (share > 0) {
    std::vector<ImVec2> arc;
    const float top = -0.5f * std::numbers::pi_v<float>;
    append_arc(arc, c, r, top, top + 2 * std::numbers::pi_v<float> * share,
               std::max(2, static_cast<int>(std::ceil(48 * share))));
    add_polyline(dl, arc, im(palette::kForecastFire), false, t);
  }
  const long percent = std::lround(100 * share);
  // Rounding must not make a chance look nil or certain when it is neither.
  const std::string label = percent == 0 && share > 0     ? "<1%"
                            : percent == 100 && share < 1 ? ">99%"
                                                          : std::to_string(percent) + "%";
  Fonts fit = fonts;
  float px = std::min(fonts.px(TextRole::Strong), 0.24f * size);
  fit.size[static_cast<int>(TextRole::Strong)] = px;
  const float room = 0.52f * size;
  if (const float width = text_size(fit, TextRole::Strong, label).x; width > room) px *= room / width;
  if (px < kSmallestLabelPx) return;
  fit.size[static_cast<int>(TextRole::Strong)] = px;
  draw_text(dl, fit, TextRole::Strong, c, im(0xFFFFFF), label, Align::Centre, Align::Centre);
}

void draw_uav(ImDrawList* dl, ImVec2 min, float size, Rgb body_rgb) {
  const ImU32 body = im(body_rgb);
  const float arm = std::max(1.5f, 0.07f * size);
  const std::array<ImVec2, 4> rotors = {point(min, size, 0.22f, 0.22f), point(min, size, 0.78f, 0.22f),
                                        point(min, size, 0.78f, 0.78f), point(min, size, 0.22f, 0.78f)};
  add_line(dl, rotors[0], rotors[2], body, arm);
  add_line(dl, rotors[1], rotors[3], body, arm);
  for (const ImVec2& r : rotors) {
    add_circle_filled(dl, r, 0.16f * size, im(palette::kUavRotor, 230), 32);
    add_circle(dl, r, 0.16f * size, body, 32, std::max(1.0f, 0.035f * size));
  }
  add_rounded_rect_filled(dl, point(min, size, 0.38f, 0.38f), point(min, size, 0.62f, 0.62f), body, 0.05f * size);
}

void draw_lost_uav(ImDrawList* dl, ImVec2 min, float size, Rgb body) {
  draw_uav(dl, min, size, body);
  dl->AddRectFilled(point(min, size, 0.04f, 0.04f), point(min, size, 0.96f, 0.96f), im(palette::kPaper, 150));
  const float t = std::max(2.0f, 0.09f * size);
  for (const auto& [color, thickness] :
       {std::pair{im(palette::kPaper), t + std::max(2.0f, 0.06f * size)}, std::pair{im(palette::kInk), t}}) {
    add_line(dl, point(min, size, 0.12f, 0.12f), point(min, size, 0.88f, 0.88f), color, thickness);
    add_line(dl, point(min, size, 0.12f, 0.88f), point(min, size, 0.88f, 0.12f), color, thickness);
  }
}

void draw_uav_number(ImDrawList* dl, ImVec2 min, float size, int uav, const Fonts& fonts) {
  const ImVec2 c = point(min, size, 0.80f, 0.20f);
  const float r = 0.21f * size;
  add_circle_filled(dl, c, r + std::max(1.0f, 0.03f * size), im(palette::kPaper), 24);
  add_circle_filled(dl, c, r, im(kUavColors[uav].path_end), 24);
  const float px = 1.45f * r;
  if (px < kSmallestLabelPx) return;
  Fonts fit = fonts;
  fit.size[static_cast<int>(TextRole::Strong)] = px;
  draw_text(dl, fit, TextRole::Strong, c, im(palette::kPaper), std::to_string(uav), Align::Centre, Align::Centre);
}

void draw_collision(ImDrawList* dl, ImVec2 centre, float size) {
  const float h = 0.14f * size;
  const float t = std::max(2.0f, 0.075f * size);
  for (const auto& [color, thickness] :
       {std::pair{im(0xFFFFFF), t + std::max(2.0f, 0.05f * size)}, std::pair{im(palette::kCollision), t}}) {
    add_line(dl, ImVec2(centre.x - h, centre.y - h), ImVec2(centre.x + h, centre.y + h), color, thickness);
    add_line(dl, ImVec2(centre.x - h, centre.y + h), ImVec2(centre.x + h, centre.y - h), color, thickness);
  }
}

void draw_arrowhead(ImDrawList* dl, ImVec2 tip, ImVec2 d, float length, float width, ImU32 color) {
  const ImVec2 back(tip.x - d.x * length, tip.y - d.y * length);
  const ImVec2 side(-d.y * 0.5f * width, d.x * 0.5f * width);
  const std::array<ImVec2, 3> corners = {tip, ImVec2(back.x + side.x, back.y + side.y),
                                         ImVec2(back.x - side.x, back.y - side.y)};
  add_convex_filled(dl, corners, color);
}

}  // namespace farlab::render
