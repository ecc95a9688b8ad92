#pragma once

#include <imgui.h>

#include <span>
#include <vector>

namespace farlab::render {

// Lines, outlines and convex fills that farlab tessellates itself, so that a picture has the same
// vertices, hence the same pixels, on every x86-64 machine. Debian's libimgui.a normalises each
// stroke and convex fill with rsqrtss, an approximation whose bits differ between Intel and AMD
// processors, and places circle points with glibc's sinf and cosf, which choose a code path by
// the processor. These use exactly rounded arithmetic and portable::sin and cos instead, and
// otherwise draw as the ImDrawList functions of the same names: the same points, half-pixel
// offsets and joins, the list's anti-aliasing flags and fringe scale. ImGui's AddRectFilled
// without rounding, AddRectFilledMultiColor, AddText and AddImage normalise nothing: use those.
// One call draws fewer than 16384 points (ImGui's 16-bit indices).

// A stroke through `points`, back to the first when `closed`. As AddPolyline.
void add_polyline(ImDrawList* dl, std::span<const ImVec2> points, ImU32 color, bool closed, float thickness);
// A convex polygon filled, its points in either winding. As AddConvexPolyFilled.
void add_convex_filled(ImDrawList* dl, std::span<const ImVec2> points, ImU32 color);

void add_line(ImDrawList* dl, ImVec2 a, ImVec2 b, ImU32 color, float thickness = 1.0f);
// A rectangle's outline, its corners rounded by `rounding` pixels. As AddRect.
void add_rect(ImDrawList* dl, ImVec2 min, ImVec2 max, ImU32 color, float rounding = 0.0f, float thickness = 1.0f);
// A filled rectangle with rounded corners. As AddRectFilled with a rounding.
void add_rounded_rect_filled(ImDrawList* dl, ImVec2 min, ImVec2 max, ImU32 color, float rounding);
// A circle's outline, a polygon of `segments` sides. As AddCircle.
void add_circle(ImDrawList* dl, ImVec2 centre, float radius, ImU32 color, int segments, float thickness = 1.0f);
// A disc, a polygon of `segments` sides. As AddCircleFilled.
void add_circle_filled(ImDrawList* dl, ImVec2 centre, float radius, ImU32 color, int segments);

// Appends the `segments` + 1 points of the arc from angle a_min to a_max (radians, clockwise on
// screen). As PathArcTo.
void append_arc(std::vector<ImVec2>& points, ImVec2 centre, float radius, float a_min, float a_max, int segments);

}  // namespace farlab::render
