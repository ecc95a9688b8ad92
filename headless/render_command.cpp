#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <memory>
#include <span>

#include "headless/command.h"
#include "headless/episode_figure.h"
#include "headless/episode_input.h"
#include "headless/figure_png.h"
#include "headless/forecast_flags.h"
#include "headless/numeric_flags.h"
#include "planners/planner_file.h"
#include "render/legend.h"
#include "render/scene_figure.h"
#include "sim/fire_chances.h"
#include "sim/forecast.h"
#include "sim/trajectory.h"

namespace farlab::headless {

namespace {

struct RenderOptions;
void check_step_flags(const RenderOptions& o);

struct RenderOptions {
  std::string scenario;
  std::string trajectory;
  std::string overlay;
  std::string planner_state;
  int step = -1;  // -1: not given
  ForecastRequest forecast;
  bool forecast_flags = false;  // any of --members, --ticks, --seed given
  int width = 1024;
  int height = 1024;
  std::string output;
};

void check_step_flags(const RenderOptions& o) {
  if (o.step >= 0 && o.trajectory.empty())
    throw UsageError(fmt::format("--step {}: counts steps of a trajectory: give --trajectory FILE", o.step));
}

bool planner_overlay_asked(const RenderOptions& o) { return o.overlay == "policy" || o.overlay == "value"; }

// The overlays of the fire itself: its arrival times, or a forecast from the state drawn.
bool fire_overlay_asked(const RenderOptions& o) { return o.overlay == "arrival" || o.overlay == "forecast"; }

void check_overlay_flags(const RenderOptions& o) {
  if (o.forecast_flags && o.overlay != "forecast")
    throw UsageError("--members, --ticks and --seed set the forecast of --overlay forecast: add it or drop them");
  if (fire_overlay_asked(o) && !o.planner_state.empty())
    throw UsageError(fmt::format("--planner-state {}: --overlay {} draws the fire, not a planner: drop one",
                                 o.planner_state, o.overlay));
  if (fire_overlay_asked(o)) return check_step_flags(o);
  if (o.overlay.empty() && !o.planner_state.empty())
    throw UsageError(
        fmt::format("--planner-state {}: give --overlay policy or --overlay value to draw it", o.planner_state));
  if (!o.overlay.empty() && o.planner_state.empty())
    throw UsageError(fmt::format(
        "--overlay {}: needs --planner-state FILE, a trained planner (train --save-planner writes planner.json)",
        o.overlay));
  check_step_flags(o);
}

// What the planner offers to draw for the visited set after `step` steps of the episode.
CellOverlay planner_overlay(const RenderOptions& o, const EpisodeInput& in) {
  const EpisodeState state = in.state(std::max(o.step, 0));
  PlannerRegistry registry;
  register_builtin_planners(registry);
  std::unique_ptr<Planner> planner;
  try {
    planner = read_planner_file(o.planner_state, in.field, registry);
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("--planner-state {}: {}", o.planner_state, e.what()));
  }
  CellOverlay seen = planner->inspect(state);
  CellOverlay overlay;
  bool any = false;
  if (o.overlay == "policy") {
    overlay.greedy = std::move(seen.greedy);
    any = std::any_of(overlay.greedy.begin(), overlay.greedy.end(), [](const auto& a) { return a.has_value(); });
  } else {
    overlay.value = std::move(seen.value);
    any = render::value_range(overlay).has_value();
  }
  if (!any)
    throw UsageError(fmt::format("--overlay {}: the {} planner of {} has nothing to draw for this state", o.overlay,
                                 planner->name(), o.planner_state));
  return overlay;
}

int run_render(const RenderOptions& o) {
  check_overlay_flags(o);
  check_png_output("--output", o.output);
  const EpisodeInput in = read_episode_input(o.scenario, o.trajectory);
  const int steps = in.steps();
  if (o.step > steps) throw UsageError(fmt::format("--step {}: {} has {} steps", o.step, o.trajectory, steps));
  if (fire_overlay_asked(o) && !in.field->dynamic())
    throw UsageError(
        fmt::format("--overlay {}: the scenario has no dynamics (SPEC section 7): nothing spreads", o.overlay));
  // With --step, the episode as it stands then, the picture of a video's frame of that step: the path so
  // far, on a dynamic field the fire and the PoIs, and the status line.
  render::SceneFigure figure = input_figure(in, o.step);
  if (planner_overlay_asked(o)) figure.scene.overlay = planner_overlay(o, in);
  figure.scene.arrival = o.overlay == "arrival";
  // The forecast starts from the state whose fire the picture shows, so that the cells burning
  // in it are the forecast's certain ones.
  if (o.overlay == "forecast") {
    const EpisodeState from = in.state(o.step >= 0 ? o.step : steps);
    figure.scene.forecast = fire_chances(forecast_fire(Present(*in.field, from), o.forecast));
  }
  figure.legend = render::scene_legend(figure.scene);
  write_figure_png(o.output, figure, o.width, o.height);
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand(
      "render",
      "Draw a scenario, or a trajectory on its scenario, as a PNG picture in the style of the paper's Figure 6");
  sub->add_option("--scenario", o->scenario, "scenario file (farlab-scenario/1 or /2)");
  sub->add_option("--trajectory", o->trajectory,
                  "trajectory file (farlab-trajectory/1 or /2); carries its scenario, so --scenario may be left out");
  sub->add_option("--overlay", o->overlay,
                  "also draw the --planner-state planner's greedy action (policy) or value (value) in each cell, or, "
                  "on a dynamic field, the step after which each cell catches fire (arrival) or, forecast from the "
                  "state drawn (SPEC section 11), each cell's chance to be burning within --ticks ticks and each "
                  "waiting PoI's chance to be lost by then (forecast)")
      ->check(CLI::IsMember({"policy", "value", "arrival", "forecast"}));
  sub->add_option("--planner-state", o->planner_state,
                  "a trained planner, as train --save-planner writes it (planner.json), trained on this scenario");
  add_number_flag(*sub, "--step", o->step,
                  "draw the episode of --trajectory as it is after this many steps: the path so far, the fire and "
                  "the PoIs then; a planner overlay for the PoIs visited by then, a forecast from then (default: the "
                  "whole episode, a planner overlay for the start and a forecast from the end)",
                  IntegerRange<int>{0});
  const std::array<CLI::Option*, 3> forecast_flags = add_forecast_flags(*sub, o->forecast);
  add_number_flag(*sub, "--width", o->width, "image width in pixels (default 1024)", kImageSides);
  add_number_flag(*sub, "--height", o->height, "image height in pixels (default 1024)", kImageSides);
  sub->add_option("-o,--output", o->output, "PNG file to write")->required();
  sub->callback([o, &run, forecast_flags] {
    o->forecast_flags =
        std::any_of(forecast_flags.begin(), forecast_flags.end(), [](const CLI::Option* f) { return f->count() > 0; });
    run = [o] { return run_render(*o); };
  });
}

}  // namespace farlab::headless
