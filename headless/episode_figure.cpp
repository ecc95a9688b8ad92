#include "headless/episode_figure.h"

namespace farlab::headless {

render::SceneFigure input_figure(const EpisodeInput& in, int step) {
  if (in.is_fleet())
    return step >= 0 ? render::fleet_frame(*in.field, in.fleet, in.planner, step)
                     : render::fleet_figure(*in.field, in.fleet, in.planner);
  return step >= 0 ? render::episode_frame(*in.field, in.episode, in.planner, step)
                   : render::episode_figure(*in.field, in.episode, in.planner);
}

}  // namespace farlab::headless
