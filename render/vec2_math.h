#pragma once

#include <imgui.h>

namespace farlab::render {

// The arithmetic of ImVec2 that render's geometry needs (ImGui keeps its own operators inside
// imgui_internal.h, behind IMGUI_DEFINE_MATH_OPERATORS, which would change every includer).
inline ImVec2 operator+(ImVec2 a, ImVec2 b) { return {a.x + b.x, a.y + b.y}; }
inline ImVec2 operator-(ImVec2 a, ImVec2 b) { return {a.x - b.x, a.y - b.y}; }
inline ImVec2 operator*(ImVec2 a, float k) { return {a.x * k, a.y * k}; }

}  // namespace farlab::render
