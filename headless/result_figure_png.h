#pragma once

#include "experiment/figures.h"

namespace farlab::headless {

// Draws an experiment's result figures offscreen into PNGs, atomically, through one OpenGL
// context and font atlas per figure size, made at its first figure, the text as large in every
// figure; a fallback to ImGui's own font is warned about on stderr.
experiment::FigurePainter result_figure_painter();

}  // namespace farlab::headless
