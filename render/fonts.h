#pragma once

#include <imgui.h>

#include <array>
#include <string>

namespace farlab::render {

// What a piece of text is, which sets its face and size.
enum class TextRole { Title, Label, Tick, Strong };
inline constexpr int kTextRoleCount = 4;

// The fonts a figure draws with and the pixel size of each role. A null font means ImGui's
// current (default) font, drawn scaled to the size.
struct Fonts {
  std::array<ImFont*, kTextRoleCount> font{};
  std::array<float, kTextRoleCount> size{13, 13, 13, 13};
  bool true_type = false;  // false: the TTF files were missing and ImGui's bitmap font stands in

  ImFont* get(TextRole role) const { return font[static_cast<int>(role)]; }
  float px(TextRole role) const { return size[static_cast<int>(role)]; }
};

// The label size that reads at print size on a figure of that many pixels: about 7-8 pt when a
// 1000-pixel square figure is printed one column (3.5 in) wide; by the geometric mean of the
// sides, so that wide and tall figures are not given the text of their short side.
float label_px_for(int width, int height);

// Adds DejaVu Sans (regular and bold, from $FARLAB_FONT_DIR or else CMake's FARLAB_FONT_DIR) to
// `atlas`, rasterised at the sizes of each role for a label size of `label_px`, before the atlas
// is built. Without the TTF files it adds ImGui's
// default font and `why` (if given) says what was missing.
Fonts add_figure_fonts(ImFontAtlas& atlas, float label_px, std::string* why = nullptr);

// Fonts for drawing without a TTF: ImGui's current font at the role sizes for `label_px`.
Fonts default_fonts(float label_px);

}  // namespace farlab::render
