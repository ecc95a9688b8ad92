#pragma once

#include "headless/episode_input.h"
#include "render/scene_figure.h"

namespace farlab::headless {

// The figure of an input's whole flight, a lone UAV's or a fleet's, or with `step` >= 0 the frame
// of that step (a video's).
render::SceneFigure input_figure(const EpisodeInput& in, int step = -1);

}  // namespace farlab::headless
