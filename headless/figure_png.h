#pragma once

#include <filesystem>

#include "render/scene_figure.h"

namespace farlab::headless {

// Draws a scene figure offscreen and writes it as a width x height PNG, atomically; a fallback
// to ImGui's own font is warned about on stderr.
void write_figure_png(const std::filesystem::path& path, const render::SceneFigure& figure, int width, int height);

}  // namespace farlab::headless
