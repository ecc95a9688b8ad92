#pragma once

#include <filesystem>
#include <memory>

#include "render/offscreen_renderer.h"

#include "render/scene_figure.h"

namespace farlab::headless {

// An offscreen renderer of width x height, text sized as OffscreenRenderer's label_px says; a
// fallback to ImGui's own font is warned about on stderr.
std::unique_ptr<render::OffscreenRenderer> make_offscreen_renderer(int width, int height, float label_px = 0);

// Draws a scene figure offscreen and writes it as a width x height PNG, atomically; a fallback
// to ImGui's own font is warned about on stderr.
void write_figure_png(const std::filesystem::path& path, const render::SceneFigure& figure, int width, int height);

}  // namespace farlab::headless
