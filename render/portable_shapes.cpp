#include "render/portable_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "render/vec2_math.h"
#include "sim/portable_math.h"

namespace farlab::render {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;
// How far a rounded corner's polygon may stray from its arc, in pixels: ImGui's default
// (ImGuiStyle::CircleTessellationMaxError), so that corners are cut as finely as before.
constexpr float kArcError = 0.30f;

ImU32 transparent(ImU32 color) { return color & ~IM_COL32_A_MASK; }
bool invisible(ImU32 color) { return (color & IM_COL32_A_MASK) == 0; }

// The unit normal to the left of travel on screen from a to b; (0, 0) where they coincide.
// The square root and the division are each exactly rounded (IEEE 754): the same bits on every
// processor, where rsqrtss's approximation differs between makers.
ImVec2 left_normal(ImVec2 a, ImVec2 b) {
  const ImVec2 d = b - a;
  const float length2 = d.x * d.x + d.y * d.y;
  if (length2 <= 0) return {0, 0};
  const float inverse = 1.0f / std::sqrt(length2);
  return {d.y * inverse, -d.x * inverse};
}

// Where a join between segments of unit normals n0 and n1 puts the edges at a distance 1: along
// their mean, 1 / cos(half the turn) long, so that both edges stay parallel to their segments;
// never more than 10, or a stroke folding back on itself would spike out of the picture.
ImVec2 miter(ImVec2 n0, ImVec2 n1) {
  const ImVec2 mean = (n0 + n1) * 0.5f;
  const float length2 = mean.x * mean.x + mean.y * mean.y;
  if (length2 <= 1e-6f) return mean;
  return mean * std::min(1.0f / length2, 100.0f);
}

// The joins of a path: each point's miter between the segments that meet there; an open path's
// ends are square to their one segment.
std::vector<ImVec2> joins_of(std::span<const ImVec2> points, bool closed) {
  const std::size_t n = points.size(), segments = closed ? n : n - 1;
  std::vector<ImVec2> normal(segments), join(n);
  for (std::size_t i = 0; i < segments; ++i) normal[i] = left_normal(points[i], points[(i + 1) % n]);
  for (std::size_t i = 0; i < n; ++i) {
    if (!closed && i == 0)
      join[i] = normal.front();
    else if (!closed && i == n - 1)
      join[i] = normal.back();
    else
      join[i] = miter(normal[(i + segments - 1) % segments], normal[i]);
  }
  return join;
}

// A rail runs beside a path at `offset` times each point's join, in one colour: a stroke's
// section is rails at its edges and fringes, a fill's border is an opaque and a clear one.
struct Rail {
  float offset;
  ImU32 color;
};

void write_triangle(ImDrawList* dl, unsigned a, unsigned b, unsigned c) {
  dl->PrimWriteIdx(static_cast<ImDrawIdx>(a));
  dl->PrimWriteIdx(static_cast<ImDrawIdx>(b));
  dl->PrimWriteIdx(static_cast<ImDrawIdx>(c));
}

int rail_indices(std::size_t points, bool closed, std::size_t rails) {
  return static_cast<int>((closed ? points : points - 1) * (rails - 1) * 6);
}

// Writes a vertex per point and rail, and two triangles per band between neighbouring rails on
// each segment, into room the caller has reserved. Returns the index of the first vertex, whose
// rails follow point by point.
unsigned write_rails(ImDrawList* dl, std::span<const ImVec2> points, std::span<const ImVec2> joins, bool closed,
                     std::span<const Rail> rails) {
  const ImVec2 uv = ImGui::GetFontTexUvWhitePixel();
  const unsigned first = dl->_VtxCurrentIdx;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (const Rail& r : rails) dl->PrimWriteVtx(points[i] + joins[i] * r.offset, uv, r.color);
  const std::size_t n = points.size(), k = rails.size();
  for (std::size_t i = 0; i < (closed ? n : n - 1); ++i) {
    const unsigned a = first + static_cast<unsigned>(i * k), b = first + static_cast<unsigned>((i + 1) % n * k);
    for (unsigned r = 0; r + 1 < k; ++r) {
      write_triangle(dl, a + r, a + r + 1, b + r + 1);
      write_triangle(dl, a + r, b + r + 1, b + r);
    }
  }
  return first;
}

// Each segment a rectangle of its own, without joins: ImGui's stroke without anti-aliasing.
void add_plain_polyline(ImDrawList* dl, std::span<const ImVec2> points, ImU32 color, bool closed, float thickness) {
  const std::size_t n = points.size(), segments = closed ? n : n - 1;
  const ImVec2 uv = ImGui::GetFontTexUvWhitePixel();
  dl->PrimReserve(static_cast<int>(segments * 6), static_cast<int>(segments * 4));
  for (std::size_t i = 0; i < segments; ++i) {
    const ImVec2 a = points[i], b = points[(i + 1) % n];
    const ImVec2 side = left_normal(a, b) * (0.5f * thickness);
    const unsigned first = dl->_VtxCurrentIdx;
    for (const ImVec2 p : {a + side, b + side, b - side, a - side}) dl->PrimWriteVtx(p, uv, color);
    write_triangle(dl, first, first + 1, first + 2);
    write_triangle(dl, first, first + 2, first + 3);
  }
}

// The points of a circle of `segments` sides and radius 1, from angle 0 clockwise on screen;
// made once per thread and count: SLEEF's sin and cos cost more than all else a circle takes.
const std::vector<ImVec2>& unit_circle(int segments) {
  thread_local std::map<int, std::vector<ImVec2>> made;
  auto [at, added] = made.try_emplace(std::max(3, segments));
  if (added) {
    const float n = static_cast<float>(at->first);
    for (int k = 0; k < at->first; ++k) {
      const float a = 2 * kPi * (static_cast<float>(k) / n);
      at->second.push_back({portable::cos(a), portable::sin(a)});
    }
  }
  return at->second;
}

std::vector<ImVec2> circle_points(ImVec2 centre, float radius, int segments) {
  const std::vector<ImVec2>& unit = unit_circle(segments);
  std::vector<ImVec2> points(unit.size());
  for (std::size_t k = 0; k < unit.size(); ++k)
    points[k] = {centre.x + unit[k].x * radius, centre.y + unit[k].y * radius};
  return points;
}

// A rectangle's corners clockwise on screen from the top left, each rounded by an arc of radius
// at most half the shorter side less a pixel (arcs never meet); square under half a pixel.
std::vector<ImVec2> rect_points(ImVec2 min, ImVec2 max, float rounding) {
  const float r = std::min({rounding, 0.5f * std::fabs(max.x - min.x) - 1.0f, 0.5f * std::fabs(max.y - min.y) - 1.0f});
  if (r < 0.5f) return {min, ImVec2(max.x, min.y), max, ImVec2(min.x, max.y)};
  // A quarter arc in pieces short enough that the chord strays at most kArcError from the arc
  // (a full circle of n pieces strays r (1 - cos(pi / n)), about r (pi / n)^2 / 2).
  const int pieces = std::max(1, static_cast<int>(std::ceil(0.25f * kPi * std::sqrt(r / (2 * kArcError)))));
  std::vector<ImVec2> quarter(pieces + 1);  // (cos, sin) from 0 to a quarter turn
  for (int j = 0; j <= pieces; ++j) {
    const float a = 0.5f * kPi * (static_cast<float>(j) / static_cast<float>(pieces));
    quarter[j] = {portable::cos(a), portable::sin(a)};
  }
  // Each corner's arc as the quarter turned by a multiple of 90 degrees: exact swaps and signs.
  const std::array<ImVec2, 4> centres = {ImVec2(min.x + r, min.y + r), ImVec2(max.x - r, min.y + r),
                                         ImVec2(max.x - r, max.y - r), ImVec2(min.x + r, max.y - r)};
  std::vector<ImVec2> points;
  points.reserve(4 * quarter.size());
  for (int corner = 0; corner < 4; ++corner)
    for (const ImVec2 q : quarter) {
      const ImVec2 turned = corner == 0   ? ImVec2(-q.x, -q.y)
                            : corner == 1 ? ImVec2(q.y, -q.x)
                            : corner == 2 ? q
                                          : ImVec2(-q.y, q.x);
      points.push_back(centres[corner] + turned * r);
    }
  return points;
}

}  // namespace

void add_polyline(ImDrawList* dl, std::span<const ImVec2> points, ImU32 color, bool closed, float thickness) {
  if (points.size() < 2 || invisible(color)) return;
  if (!(dl->Flags & ImDrawListFlags_AntiAliasedLines)) return add_plain_polyline(dl, points, color, closed, thickness);
  // A fringe of _FringeScale pixels fading to clear on each side. A stroke no thicker than the
  // fringe is a line of full colour between two fringes; a thicker one is opaque across its
  // thickness less one fringe, so that half coverage falls at half the thickness. ImGui's baked
  // line textures (AntiAliasedLinesUseTex) hold the same profile: the geometry serves every width.
  const float fringe = dl->_FringeScale;
  const bool thin = thickness <= fringe;
  const float half = 0.5f * (std::max(thickness, 1.0f) - fringe);
  const ImU32 clear = transparent(color);
  const std::array<Rail, 3> thin_rails = {{{fringe, clear}, {0, color}, {-fringe, clear}}};
  const std::array<Rail, 4> thick_rails = {
      {{half + fringe, clear}, {half, color}, {-half, color}, {-half - fringe, clear}}};
  const std::span<const Rail> rails = thin ? std::span<const Rail>(thin_rails) : std::span<const Rail>(thick_rails);
  dl->PrimReserve(rail_indices(points.size(), closed, rails.size()), static_cast<int>(points.size() * rails.size()));
  write_rails(dl, points, joins_of(points, closed), closed, rails);
}

void add_convex_filled(ImDrawList* dl, std::span<const ImVec2> points, ImU32 color) {
  const std::size_t n = points.size();
  if (n < 3 || invisible(color)) return;
  const auto fan = [&](unsigned first, unsigned stride) {
    for (unsigned i = 1; i + 1 < n; ++i) write_triangle(dl, first, first + i * stride, first + (i + 1) * stride);
  };
  const int fan_indices = static_cast<int>((n - 2) * 3);
  if (!(dl->Flags & ImDrawListFlags_AntiAliasedFill)) {
    const ImVec2 uv = ImGui::GetFontTexUvWhitePixel();
    dl->PrimReserve(fan_indices, static_cast<int>(n));
    const unsigned first = dl->_VtxCurrentIdx;
    for (const ImVec2 p : points) dl->PrimWriteVtx(p, uv, color);
    return fan(first, 1);
  }
  // The edge fades to clear across one fringe centred on it, outwards being to the left of
  // travel for points clockwise on screen (twice the signed area positive, y pointing down).
  float area2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const ImVec2 a = points[i], b = points[(i + 1) % n];
    area2 += a.x * b.y - b.x * a.y;
  }
  const float out = (area2 < 0 ? -0.5f : 0.5f) * dl->_FringeScale;
  const std::array<Rail, 2> rails = {{{-out, color}, {out, transparent(color)}}};
  dl->PrimReserve(fan_indices + rail_indices(n, true, rails.size()), static_cast<int>(n * rails.size()));
  fan(write_rails(dl, points, joins_of(points, true), true, rails), 2);  // the inner rail's polygon
}

void add_line(ImDrawList* dl, ImVec2 a, ImVec2 b, ImU32 color, float thickness) {
  // Through pixel centres, as AddLine: a one-pixel line along integer coordinates covers one row.
  const std::array<ImVec2, 2> points = {a + ImVec2(0.5f, 0.5f), b + ImVec2(0.5f, 0.5f)};
  add_polyline(dl, points, color, false, thickness);
}

void add_rect(ImDrawList* dl, ImVec2 min, ImVec2 max, ImU32 color, float rounding, float thickness) {
  // Through the centres of the border pixels, as AddRect; without anti-aliasing 0.49 at the far
  // edges (AddRect's), so that the rasteriser still fills the last row and column.
  const float far = dl->Flags & ImDrawListFlags_AntiAliasedLines ? 0.5f : 0.49f;
  add_polyline(dl, rect_points(min + ImVec2(0.5f, 0.5f), max - ImVec2(far, far), rounding), color, true, thickness);
}

void add_rounded_rect_filled(ImDrawList* dl, ImVec2 min, ImVec2 max, ImU32 color, float rounding) {
  const std::vector<ImVec2> points = rect_points(min, max, rounding);
  if (points.size() == 4) return dl->AddRectFilled(min, max, color);  // square: ImGui's exact rectangle
  add_convex_filled(dl, points, color);
}

void add_circle(ImDrawList* dl, ImVec2 centre, float radius, ImU32 color, int segments, float thickness) {
  if (radius <= 0 || invisible(color)) return;
  // Half a pixel in, as AddCircle: a one-pixel outline of a disc of the same radius covers its edge.
  add_polyline(dl, circle_points(centre, radius - 0.5f, segments), color, true, thickness);
}

void add_circle_filled(ImDrawList* dl, ImVec2 centre, float radius, ImU32 color, int segments) {
  if (radius <= 0 || invisible(color)) return;
  add_convex_filled(dl, circle_points(centre, radius, segments), color);
}

void append_arc(std::vector<ImVec2>& points, ImVec2 centre, float radius, float a_min, float a_max, int segments) {
  segments = std::max(1, segments);
  for (int i = 0; i <= segments; ++i) {
    const float a = a_min + (a_max - a_min) * (static_cast<float>(i) / static_cast<float>(segments));
    points.push_back({centre.x + portable::cos(a) * radius, centre.y + portable::sin(a) * radius});
  }
}

}  // namespace farlab::render
