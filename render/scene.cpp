#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/marks.h"
#include "render/palette.h"

namespace farlab::render {

namespace {

ImVec2 operator+(ImVec2 a, ImVec2 b) { return {a.x + b.x, a.y + b.y}; }
ImVec2 operator-(ImVec2 a, ImVec2 b) { return {a.x - b.x, a.y - b.y}; }
ImVec2 operator*(ImVec2 a, float k) { return {a.x * k, a.y * k}; }

// Cell borders as one-pixel rectangles: exact pixels, where anti-aliased lines would smear
// each border over two.
void draw_grid(ImDrawList* dl, const FieldView& v) {
  const float t = std::max(1.0f, std::round(v.cell / 70.0f));
  const ImU32 grid = im(palette::kGrid);
  const ImVec2 max = v.max();
  for (int x = 1; x < v.width; ++x) {
    const float px = v.origin.x + x * v.cell - std::floor(0.5f * t);
    dl->AddRectFilled(ImVec2(px, v.origin.y), ImVec2(px + t, max.y), grid);
  }
  for (int y = 1; y < v.height; ++y) {
    const float py = v.origin.y + y * v.cell - std::floor(0.5f * t);
    dl->AddRectFilled(ImVec2(v.origin.x, py), ImVec2(max.x, py + t), grid);
  }
}

void draw_frame(ImDrawList* dl, const FieldView& v) {
  const float t = std::max(1.0f, std::round(v.cell / 40.0f));
  const ImU32 frame = im(palette::kFrame);
  const ImVec2 a = v.origin, b = v.max();
  dl->AddRectFilled(ImVec2(a.x - t, a.y - t), ImVec2(b.x + t, a.y), frame);
  dl->AddRectFilled(ImVec2(a.x - t, b.y), ImVec2(b.x + t, b.y + t), frame);
  dl->AddRectFilled(ImVec2(a.x - t, a.y), ImVec2(a.x, b.y), frame);
  dl->AddRectFilled(ImVec2(b.x, a.y), ImVec2(b.x + t, b.y), frame);
}

void draw_value_heat(ImDrawList* dl, const FieldView& v, const Field& field, const CellOverlay& overlay) {
  const auto range = value_range(overlay);
  if (!range) return;
  const double span = range->second - range->first;
  for (int i = 0; i < std::min<int>(field.cell_count(), static_cast<int>(overlay.value.size())); ++i) {
    const double value = overlay.value[i];
    if (!std::isfinite(value) || field.kind(i) != CellKind::Free) continue;
    const float t = span > 0 ? static_cast<float>((value - range->first) / span) : 1.0f;
    const Cell c = field.cell(i);
    dl->AddRectFilled(v.corner(c), v.at(c, 1, 1), im(mix(palette::kValueLow, palette::kValueHigh, t)));
  }
}

void draw_greedy_arrows(ImDrawList* dl, const FieldView& v, const Field& field, const CellOverlay& overlay) {
  const ImU32 color = im(palette::kArrow);
  const float t = std::max(1.5f, 0.045f * v.cell);
  for (int i = 0; i < std::min<int>(field.cell_count(), static_cast<int>(overlay.greedy.size())); ++i) {
    if (!overlay.greedy[i] || field.blocked(i)) continue;
    const Cell c = field.cell(i);
    const ImVec2 centre = v.centre(c);
    const int a = static_cast<int>(*overlay.greedy[i]);
    if (*overlay.greedy[i] == Action::Land) {
      dl->AddCircle(centre, 0.16f * v.cell, color, 24, t);
      dl->AddCircleFilled(centre, 0.06f * v.cell, color, 12);
      continue;
    }
    const ImVec2 d(static_cast<float>(kActionDx[a]), static_cast<float>(kActionDy[a]));
    const ImVec2 tail = centre - d * (0.28f * v.cell), tip = centre + d * (0.30f * v.cell);
    dl->AddLine(tail, centre + d * (0.12f * v.cell), color, t);
    draw_arrowhead(dl, tip, d, 0.2f * v.cell, 0.22f * v.cell, color);
  }
}

// The path in step order, light to dark, with an arrowhead on each move. Each move keeps to
// the right of its direction of travel, so that flying a corridor out and back shows two lanes
// with opposite arrows instead of one line drawn over itself.
void draw_path(ImDrawList* dl, const FieldView& v, const Scene& scene) {
  struct Move {
    ImVec2 from, to, d, n;
    int step;
  };
  std::vector<Move> moves;
  for (std::size_t i = 0; i + 1 < scene.path.size(); ++i) {
    const Cell a = scene.path[i], b = scene.path[i + 1];
    if (a == b) continue;  // a collision, an attempt to leave the field, a hover or the landing
    const ImVec2 d(static_cast<float>(b.x - a.x), static_cast<float>(b.y - a.y));
    moves.push_back({v.centre(a), v.centre(b), d, ImVec2(-d.y, d.x), static_cast<int>(i) + 1});
  }
  if (moves.empty()) return;
  const float lane = 0.12f * v.cell;
  const float thickness = std::max(2.0f, 0.075f * v.cell);
  const int steps = std::max(scene.path_steps, moves.back().step);
  const auto color = [&](int step) { return im(path_color(steps > 1 ? (step - 1.0f) / (steps - 1.0f) : 0.0f)); };

  // Each move from its start corner to its end corner; a corner joins two lanes.
  std::vector<ImVec2> corners;
  std::vector<std::size_t> first_corner;  // index of each move's first point in `corners`
  corners.push_back(moves[0].from + moves[0].n * lane);
  for (std::size_t k = 0; k < moves.size(); ++k) {
    first_corner.push_back(corners.size() - 1);
    const Move& m = moves[k];
    if (k + 1 == moves.size()) {
      corners.push_back(m.to + m.n * lane);
      break;
    }
    const Move& next = moves[k + 1];
    const float dot = m.d.x * next.d.x + m.d.y * next.d.y;
    if (dot < -0.5f) {  // a U-turn: swing round in front of the centre
      corners.push_back(m.to + (m.n + m.d) * lane);
      corners.push_back(m.to + (next.n + m.d) * lane);
    } else if (dot > 0.5f) {
      corners.push_back(m.to + m.n * lane);
    } else {
      corners.push_back(m.to + (m.n + next.n) * lane);
    }
  }
  first_corner.push_back(corners.size() - 1);

  for (std::size_t k = 0; k < moves.size(); ++k) {
    const ImU32 c = color(moves[k].step);
    for (std::size_t p = first_corner[k]; p < first_corner[k + 1]; ++p) {
      dl->AddLine(corners[p], corners[p + 1], c, thickness);
      dl->AddCircleFilled(corners[p + 1], 0.5f * thickness, c, 12);  // a round joint
    }
  }
  // Arrowheads on top of the lines, at the border between the two cells of each move.
  const int every = std::max(1, static_cast<int>(std::ceil(22.0f / v.cell)));
  for (std::size_t k = 0; k < moves.size(); k += every) {
    const Move& m = moves[k];
    const ImVec2 mid = (m.from + m.to) * 0.5f + m.n * lane + m.d * (0.13f * v.cell);
    draw_arrowhead(dl, mid, m.d, 0.27f * v.cell, 0.25f * v.cell, color(m.step));
  }
}

}  // namespace

std::optional<std::pair<double, double>> value_range(const CellOverlay& overlay) {
  std::optional<std::pair<double, double>> r;
  for (double value : overlay.value) {
    if (!std::isfinite(value)) continue;
    if (!r) r = {value, value};
    r->first = std::min(r->first, value);
    r->second = std::max(r->second, value);
  }
  return r;
}

Scene episode_scene(const Field& field, std::span<const Action> actions, int step) {
  Scene s;
  s.field = &field;
  const Replay r = replay(field, actions);
  const int total = static_cast<int>(r.steps_taken());
  const int k = step < 0 ? total : std::min(step, total);
  s.path.assign(r.cells.begin(), r.cells.begin() + k + 1);
  s.path_steps = total;
  s.rescue_step = r.rescue_step;
  for (int& at : s.rescue_step)
    if (at > k) at = -1;
  for (int i = 0; i < k; ++i) {
    if (r.results[i].event != StepEvent::Collision) continue;
    const Cell from = r.cells[i];
    const int a = static_cast<int>(actions[i]);
    s.collisions.push_back({from, Cell{from.x + kActionDx[a], from.y + kActionDy[a]}, i + 1});
  }
  s.uav = r.cells[k];
  return s;
}

void draw_scene(ImDrawList* dl, const FieldView& v, const Scene& scene, const Fonts& fonts, bool background) {
  const Field& field = *scene.field;
  if (background) dl->AddRectFilled(v.origin, v.max(), im(palette::kPaper));
  for (int i = 0; i < field.cell_count(); ++i) {
    const ImVec2 min = v.corner(field.cell(i));
    switch (field.kind(i)) {
      case CellKind::Free: break;
      case CellKind::Fire: draw_fire(dl, min, v.cell); break;
      case CellKind::Obstacle: draw_obstacle(dl, min, v.cell); break;
      case CellKind::Base: draw_base(dl, min, v.cell); break;
    }
  }
  if (scene.overlay) draw_value_heat(dl, v, field, *scene.overlay);
  draw_grid(dl, v);
  draw_frame(dl, v);
  if (scene.overlay) draw_greedy_arrows(dl, v, field, *scene.overlay);
  draw_path(dl, v, scene);
  for (int p = 0; p < field.poi_count(); ++p) {
    const Poi& poi = field.pois()[p];
    const int at = p < static_cast<int>(scene.rescue_step.size()) ? scene.rescue_step[p] : -1;
    const std::string label = at >= 0 && scene.number_rescues ? std::to_string(at) : std::string();
    draw_poi(dl, v.corner(poi.cell), v.cell, poi.risk, at >= 0, label, fonts);
  }
  for (const CollisionMark& c : scene.collisions) {
    const ImVec2 a = v.centre(c.from), b = v.centre(c.into);
    draw_collision(dl, (a + b) * 0.5f, v.cell);
  }
  if (scene.uav) {
    const float size = 0.8f * v.cell;
    const ImVec2 c = v.centre(*scene.uav);
    draw_uav(dl, ImVec2(c.x - 0.5f * size, c.y - 0.5f * size), size);
  }
}

}  // namespace farlab::render
