#include "render/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "render/marks.h"
#include "render/palette.h"
#include "render/portable_shapes.h"
#include "render/record_view.h"
#include "render/text.h"
#include "render/vec2_math.h"
#include "sim/world.h"

namespace farlab::render {

namespace {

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

// The frame of an irregular field: the edges of the cells the UAV may fly over that face the
// field's edge or a no-fly cell.
void draw_area_outline(ImDrawList* dl, const FieldView& v, const Field& field) {
  const float t = std::max(1.0f, std::round(v.cell / 40.0f));
  const ImU32 frame = im(palette::kFrame);
  for (int i = 0; i < field.cell_count(); ++i) {
    if (field.kind(i) == CellKind::NoFly) continue;
    const Cell c = field.cell(i);
    const ImVec2 a = v.corner(c), b = v.at(c, 1, 1);
    for (int d = 0; d < 4; ++d) {
      const Cell n{c.x + kActionDx[d], c.y + kActionDy[d]};
      if (field.inside(n) && field.kind(field.index(n)) != CellKind::NoFly) continue;
      const ImVec2 from(d == 1 ? b.x : a.x, d == 2 ? b.y : a.y), to(d == 3 ? a.x : b.x, d == 0 ? a.y : b.y);
      dl->AddRectFilled(ImVec2(from.x - 0.5f * t, from.y - 0.5f * t), ImVec2(to.x + 0.5f * t, to.y + 0.5f * t), frame);
    }
  }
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
    if (!overlay.greedy[i] || field.blocked(i) || field.kind(i) == CellKind::NoFly) continue;
    const Cell c = field.cell(i);
    const ImVec2 centre = v.centre(c);
    const int a = static_cast<int>(*overlay.greedy[i]);
    if (*overlay.greedy[i] == Action::Land) {
      add_circle(dl, centre, 0.16f * v.cell, color, 24, t);
      add_circle_filled(dl, centre, 0.06f * v.cell, color, 12);
      continue;
    }
    const ImVec2 d(static_cast<float>(kActionDx[a]), static_cast<float>(kActionDy[a]));
    const ImVec2 tail = centre - d * (0.28f * v.cell), tip = centre + d * (0.30f * v.cell);
    add_line(dl, tail, centre + d * (0.12f * v.cell), color, t);
    draw_arrowhead(dl, tip, d, 0.2f * v.cell, 0.22f * v.cell, color);
  }
}

// How far right of the cells' centres UAV u's path keeps, as a share of a cell: UAVs flying a
// corridor the same way keep lanes of their own; the lone UAV's is the first.
constexpr std::array<float, kMaxFleet> kLanes = {0.12f, 0.24f, 0.04f, 0.32f, 0.18f, 0.08f, 0.28f, 0.36f};

// UAV u's path in step order, light to dark in its colours, with an arrowhead on each move. Each
// move keeps to the right of its direction of travel, so that flying a corridor out and back
// shows two lanes with opposite arrows instead of one line drawn over itself.
void draw_path(ImDrawList* dl, const FieldView& v, const std::vector<Cell>& path, int uav, int path_steps) {
  struct Move {
    ImVec2 from, to, d, n;
    int step;
  };
  std::vector<Move> moves;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Cell a = path[i], b = path[i + 1];
    if (a == b) continue;  // a collision, an attempt to leave the field, a hover or the landing
    const ImVec2 d(static_cast<float>(b.x - a.x), static_cast<float>(b.y - a.y));
    moves.push_back({v.centre(a), v.centre(b), d, ImVec2(-d.y, d.x), static_cast<int>(i) + 1});
  }
  if (moves.empty()) return;
  const float lane = kLanes[uav] * v.cell;
  const float thickness = std::max(2.0f, 0.075f * v.cell);
  const int steps = std::max(path_steps, moves.back().step);
  const auto color = [&](int step) {
    return im(path_color(steps > 1 ? (step - 1.0f) / (steps - 1.0f) : 0.0f, uav));
  };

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
      add_line(dl, corners[p], corners[p + 1], c, thickness);
      add_circle_filled(dl, corners[p + 1], 0.5f * thickness, c, 12);  // a round joint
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

// The UAVs' markers, those sharing a cell (the base, at the start and after landings) side by
// side in it; a lone UAV's fills 0.8 of its cell. A fleet's carry their numbers.
void draw_uavs(ImDrawList* dl, const FieldView& v, const Scene& scene, const Fonts& fonts) {
  const int count = static_cast<int>(scene.flights.size());
  for (int u = 0; u < count; ++u) {
    const Flight& f = scene.flights[u];
    if (!f.uav) continue;
    int sharing = 0, place = 0;  // markers on this cell, and this one's place among them
    for (int w = 0; w < count; ++w) {
      if (scene.flights[w].uav != f.uav) continue;
      ++sharing;
      if (w < u) ++place;
    }
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<float>(sharing))));
    const int rows = (sharing + side - 1) / side;
    const float slot = v.cell / static_cast<float>(side);
    const float size = sharing == 1 ? 0.8f * v.cell : 0.94f * slot;
    const ImVec2 centre = sharing == 1 ? v.centre(*f.uav)
                                       : v.corner(*f.uav) + ImVec2((place % side + 0.5f) * slot,
                                                                   (place / side + 0.5f) * slot +
                                                                       0.5f * (side - rows) * slot);
    const ImVec2 min(centre.x - 0.5f * size, centre.y - 0.5f * size);
    const Rgb body = kUavColors[u].body;
    if (f.fate == UavFate::Lost)
      draw_lost_uav(dl, min, size, body);
    else
      draw_uav(dl, min, size, body);
    if (count > 1) draw_uav_number(dl, min, size, u, fonts);
  }
}

// Cells the fire reaches after the start, tinted from soon to late, each with its step when
// the cell is large enough to read it; cells burning in the scene's state are left to the fire.
void draw_arrival(ImDrawList* dl, const FieldView& v, const Scene& scene, const Fonts& fonts) {
  const Field& field = *scene.field;
  const std::vector<int> steps = arrival_steps(field);
  const auto range = arrival_range(steps);
  if (!range) return;
  const auto [first, last] = *range;
  Fonts fit = fonts;
  fit.size[static_cast<int>(TextRole::Label)] = std::min(fonts.px(TextRole::Label), 0.26f * v.cell);
  for (int i = 0; i < field.cell_count(); ++i) {
    if (steps[i] == kNeverBurns || steps[i] == 0) continue;
    if (scene.state && burning(field, *scene.state, i)) continue;
    const Cell c = field.cell(i);
    const float t = last > first ? static_cast<float>(steps[i] - first) / static_cast<float>(last - first) : 0.0f;
    dl->AddRectFilled(v.corner(c), v.at(c, 1, 1), im(mix(palette::kArrivalSoon, palette::kArrivalLate, t)));
    if (v.cell >= 18)
      draw_text(dl, fit, TextRole::Label, v.at(c, 0.06f, 0.17f), im(palette::kInk), std::to_string(steps[i]),
                Align::Start, Align::Centre);  // a corner a PoI's disc leaves free
  }
}

// Cells burning in the scene's state are left to the fire, and a cell no member burns to the
// paper: the tint's alpha is the chance.
void draw_forecast_heat(ImDrawList* dl, const FieldView& v, const Scene& scene) {
  const Field& field = *scene.field;
  const std::vector<double>& chance = scene.forecast->burning;
  for (int i = 0; i < std::min<int>(field.cell_count(), static_cast<int>(chance.size())); ++i) {
    if (field.kind(i) != CellKind::Free || !(chance[i] > 0)) continue;
    if (scene.state && burning(field, *scene.state, i)) continue;
    const auto alpha = static_cast<std::uint8_t>(std::lround(255 * std::min(chance[i], 1.0)));
    const Cell c = field.cell(i);
    dl->AddRectFilled(v.corner(c), v.at(c, 1, 1), im(palette::kForecastFire, alpha));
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

std::vector<int> arrival_steps(const Field& field) {
  std::vector<int> steps(field.cell_count(), kNeverBurns);
  if (!field.dynamic()) return steps;
  for (int i = 0; i < field.cell_count(); ++i)
    if (const int t = field.fire().ignition_tick(i); t != kNeverBurns) steps[i] = t * field.tick_every();
  return steps;
}

std::optional<std::pair<int, int>> arrival_range(std::span<const int> steps) {
  std::optional<std::pair<int, int>> r;
  for (int s : steps) {
    if (s == kNeverBurns || s == 0) continue;
    if (!r) r = {s, s};
    r->first = std::min(r->first, s);
    r->second = std::max(r->second, s);
  }
  return r;
}

namespace {

using namespace record_view;

template <class Record>
Scene scene_of(const Field& field, const Record& r, int step) {
  if (r.states.empty()) return scene_of(field, start_of(field, r), step);
  Scene s;
  s.field = &field;
  const int total = r.steps();
  const int k = step < 0 ? total : std::min(step, total);
  s.path_steps = total;
  s.rescue_step = r.rescue_step;
  for (int& at : s.rescue_step)
    if (at > k) at = -1;
  for (int u = 0; u < uav_count(r); ++u) {
    Flight& f = s.flights.emplace_back();
    for (int i = 0; i <= k; ++i) f.path.push_back(cell_at(field, r, i, u));
    f.uav = f.path.back();
    f.fate = fate_of(end_at(r, k, u));
  }
  for (int i = 0; i < k; ++i)
    for (int u = 0; u < uav_count(r); ++u) {
      const StepResult* result = result_at(r, i, u);
      if (!result || result->event != StepEvent::Collision) continue;
      const Cell from = cell_at(field, r, i, u);
      const int a = static_cast<int>(action_at(r, i, u));
      s.collisions.push_back({from, Cell{from.x + kActionDx[a], from.y + kActionDy[a]}, i + 1});
    }
  if (field.dynamic()) s.state = world_at(r, k);
  return s;
}

}  // namespace

Scene episode_scene(const Field& field, const EpisodeRecord& episode, int step) {
  return scene_of(field, episode, step);
}

Scene fleet_scene(const Field& field, const FleetRecord& episode, int step) {
  return scene_of(field, episode, step);
}

void draw_scene(ImDrawList* dl, const FieldView& v, const Scene& scene, const Fonts& fonts, bool background) {
  const Field& field = *scene.field;
  if (background) dl->AddRectFilled(v.origin, v.max(), im(palette::kPaper));
  const bool now = scene.state && field.dynamic();  // the world of the state shown
  for (int i = 0; i < field.cell_count(); ++i) {
    const ImVec2 min = v.corner(field.cell(i));
    switch (field.kind(i)) {
      case CellKind::Free:
        if (now && burning(field, *scene.state, i)) draw_fire(dl, min, v.cell);
        break;
      case CellKind::NoFly: break;  // drawn over the grid, below
      case CellKind::Fire: draw_fire(dl, min, v.cell); break;
      case CellKind::Obstacle: draw_obstacle(dl, min, v.cell); break;
      case CellKind::Base: draw_base(dl, min, v.cell); break;
    }
  }
  if (scene.overlay) draw_value_heat(dl, v, field, *scene.overlay);
  if (scene.arrival) draw_arrival(dl, v, scene, fonts);
  if (scene.forecast) draw_forecast_heat(dl, v, scene);
  draw_grid(dl, v);
  if (field.scenario().no_fly.empty()) {
    draw_frame(dl, v);
  } else {
    for (Cell c : field.scenario().no_fly) draw_no_fly(dl, v.corner(c), v.cell);
    draw_area_outline(dl, v, field);
  }
  if (scene.overlay) draw_greedy_arrows(dl, v, field, *scene.overlay);
  for (int u = 0; u < static_cast<int>(scene.flights.size()); ++u)
    draw_path(dl, v, scene.flights[u].path, u, scene.path_steps);
  for (int p = 0; p < field.poi_count(); ++p) {
    const Poi& poi = field.pois()[p];
    const Cell cell = now ? field.cell(poi_cell(field, *scene.state, p)) : poi.cell;
    if (now && scene.state->lost.contains(p)) {
      draw_lost_poi(dl, v.corner(cell), v.cell);
      continue;
    }
    const int at = p < static_cast<int>(scene.rescue_step.size()) ? scene.rescue_step[p] : -1;
    const std::string label = at >= 0 && scene.number_rescues ? std::to_string(at) : std::string();
    draw_poi(dl, v.corner(cell), v.cell, now ? poi_risk(field, *scene.state, p) : poi.risk, at >= 0, label, fonts);
    if (scene.forecast && p < static_cast<int>(scene.forecast->lost.size()) && std::isfinite(scene.forecast->lost[p]))
      draw_lost_chance(dl, v.corner(cell), v.cell, scene.forecast->lost[p], fonts);
  }
  for (const CollisionMark& c : scene.collisions) {
    const ImVec2 a = v.centre(c.from), b = v.centre(c.into);
    draw_collision(dl, (a + b) * 0.5f, v.cell);
  }
  draw_uavs(dl, v, scene, fonts);
}

}  // namespace farlab::render
