#pragma once

#include <imgui.h>

#include <span>
#include <string>
#include <string_view>

#include "render/fonts.h"

namespace farlab::render {

// Where text sits relative to the point it is drawn at.
enum class Align { Start, Centre, End };

// The size text of that role takes, in pixels.
ImVec2 text_size(const Fonts& fonts, TextRole role, std::string_view text);

// The fonts with `role` shrunk so that every one of `texts` fits in `room` pixels (never grown).
Fonts fit_role(const Fonts& fonts, TextRole role, std::span<const std::string> texts, float room);

// Draws text of a role so that `at` is at its start, centre or end on each axis.
void draw_text(ImDrawList* dl, const Fonts& fonts, TextRole role, ImVec2 at, ImU32 color, std::string_view text,
               Align horizontal = Align::Start, Align vertical = Align::Start);

// Draws text turned a quarter turn anticlockwise (reading bottom to top), centred on `centre`:
// the y-axis labels of charts. ImGui has no rotated text, so the glyph quads are turned.
void draw_text_upward(ImDrawList* dl, const Fonts& fonts, TextRole role, ImVec2 centre, ImU32 color,
                      std::string_view text);

}  // namespace farlab::render
