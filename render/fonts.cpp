#include "render/fonts.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

namespace farlab::render {

namespace {

// Role sizes relative to the label size: title, label, tick labels, strong (numbers in cells).
constexpr std::array<float, kTextRoleCount> kRoleScale = {1.3f, 1.0f, 0.86f, 1.0f};
constexpr std::array<bool, kTextRoleCount> kRoleBold = {true, false, false, true};

// Latin-1, plus the dashes, bullet, arrows, minus, multiplication and check mark figures use.
constexpr ImWchar kGlyphRanges[] = {0x0020, 0x00FF, 0x2013, 0x2014, 0x2022, 0x2022, 0x2190,
                                    0x2193, 0x2212, 0x2212, 0x2713, 0x2713, 0};

// The folder of the TTF files: $FARLAB_FONT_DIR, else the one CMake was configured with.
std::string font_path(bool bold) {
  const char* dir = std::getenv("FARLAB_FONT_DIR");
  return std::string(dir && *dir ? dir : FARLAB_FONT_DIR) + (bold ? "/DejaVuSans-Bold.ttf" : "/DejaVuSans.ttf");
}

// The whole file in ImGui-allocated memory the atlas takes ownership of; empty if unreadable.
// Read here rather than by AddFontFromFileTTF, which asserts on a missing file.
std::vector<char> read_font(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

float label_px_for(int width, int height) {
  return std::clamp(0.026f * std::sqrt(static_cast<float>(width) * static_cast<float>(height)), 11.0f, 96.0f);
}

Fonts default_fonts(float label_px) {
  Fonts f;
  for (int r = 0; r < kTextRoleCount; ++r) f.size[r] = std::round(label_px * kRoleScale[r]);
  return f;
}

Fonts add_figure_fonts(ImFontAtlas& atlas, float label_px, std::string* why) {
  Fonts f = default_fonts(label_px);
  std::array<std::vector<char>, 2> data = {read_font(font_path(false)), read_font(font_path(true))};
  if (data[0].empty() || data[1].empty()) {
    if (why) *why = "cannot read " + font_path(data[0].empty() ? false : true) + ": using ImGui's default font";
    f.font.fill(atlas.AddFontDefault());
    return f;
  }
  for (int r = 0; r < kTextRoleCount; ++r) {
    const std::vector<char>& bytes = data[kRoleBold[r] ? 1 : 0];
    void* owned = ImGui::MemAlloc(bytes.size());  // the atlas frees it
    std::copy(bytes.begin(), bytes.end(), static_cast<char*>(owned));
    ImFontConfig config;
    // Figures are drawn at 1:1 pixels: two horizontal samples per pixel are enough and keep
    // the atlas small and fast to build.
    config.OversampleH = 2;
    config.OversampleV = 1;
    f.font[r] = atlas.AddFontFromMemoryTTF(owned, static_cast<int>(bytes.size()), f.size[r], &config, kGlyphRanges);
  }
  f.true_type = true;
  return f;
}

}  // namespace farlab::render
