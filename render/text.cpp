#include "render/text.h"

#include <algorithm>
#include <cmath>

namespace farlab::render {

namespace {

ImFont* font_of(const Fonts& fonts, TextRole role) {
  ImFont* f = fonts.get(role);
  return f ? f : ImGui::GetFont();
}

float offset(Align a, float extent) {
  switch (a) {
    case Align::Start: return 0;
    case Align::Centre: return -0.5f * extent;
    case Align::End: return -extent;
  }
  return 0;
}

}  // namespace

ImVec2 text_size(const Fonts& fonts, TextRole role, std::string_view text) {
  return font_of(fonts, role)->CalcTextSizeA(fonts.px(role), 1e9f, 0, text.data(), text.data() + text.size());
}

Fonts fit_role(const Fonts& fonts, TextRole role, std::span<const std::string> texts, float room) {
  float widest = 0;
  for (const std::string& t : texts) widest = std::max(widest, text_size(fonts, role, t).x);
  Fonts out = fonts;
  if (widest > room && room > 0) out.size[static_cast<int>(role)] = std::floor(fonts.px(role) * room / widest);
  return out;
}

void draw_text(ImDrawList* dl, const Fonts& fonts, TextRole role, ImVec2 at, ImU32 color, std::string_view text,
               Align horizontal, Align vertical) {
  const ImVec2 size = text_size(fonts, role, text);
  // Whole pixels: glyphs rasterised at their drawn size stay sharp only on the pixel grid.
  const ImVec2 pos(std::round(at.x + offset(horizontal, size.x)), std::round(at.y + offset(vertical, size.y)));
  dl->AddText(font_of(fonts, role), fonts.px(role), pos, color, text.data(), text.data() + text.size());
}

void draw_text_upward(ImDrawList* dl, const Fonts& fonts, TextRole role, ImVec2 centre, ImU32 color,
                      std::string_view text) {
  const ImVec2 size = text_size(fonts, role, text);
  const int first = dl->VtxBuffer.Size;
  const ImVec2 pos(std::round(centre.x - 0.5f * size.x), std::round(centre.y - 0.5f * size.y));
  // AddText skips glyphs outside the clip rectangle before they are turned; near an edge the
  // unturned text can stick out, so clip nothing while adding it.
  dl->PushClipRect(ImVec2(-1e5f, -1e5f), ImVec2(1e5f, 1e5f), false);
  dl->AddText(font_of(fonts, role), fonts.px(role), pos, color, text.data(), text.data() + text.size());
  dl->PopClipRect();
  const ImVec2 mid(pos.x + 0.5f * size.x, pos.y + 0.5f * size.y);
  // (x, y) -> (y, -x) about the centre: a quarter turn anticlockwise on a y-down screen.
  for (int i = first; i < dl->VtxBuffer.Size; ++i) {
    ImVec2& p = dl->VtxBuffer[i].pos;
    const float dx = p.x - mid.x, dy = p.y - mid.y;
    p = ImVec2(std::round(centre.x) + dy, std::round(centre.y) - dx);
  }
}

}  // namespace farlab::render
