#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <span>

#include "headless/command.h"
#include "headless/episode_input.h"
#include "headless/figure_png.h"
#include "planners/planner_file.h"
#include "render/legend.h"
#include "render/scene_figure.h"
#include "sim/trajectory.h"

namespace farlab::headless {

namespace {

struct RenderOptions {
  std::string scenario;
  std::string trajectory;
  std::string overlay;
  std::string planner_state;
  int step = -1;  // -1: not given
  int width = 1024;
  int height = 1024;
  std::string output;
};

void check_overlay_flags(const RenderOptions& o) {
  if (o.overlay.empty() && !o.planner_state.empty())
    throw UsageError(
        fmt::format("--planner-state {}: give --overlay policy or --overlay value to draw it", o.planner_state));
  if (!o.overlay.empty() && o.planner_state.empty())
    throw UsageError(fmt::format(
        "--overlay {}: needs --planner-state FILE, a trained planner (train --save-planner writes planner.json)",
        o.overlay));
  if (o.step >= 0 && o.overlay.empty())
    throw UsageError(fmt::format("--step {}: picks the state --overlay draws: give --overlay", o.step));
  if (o.step >= 0 && o.trajectory.empty())
    throw UsageError(fmt::format("--step {}: counts steps of a trajectory: give --trajectory FILE", o.step));
}

// What the planner offers to draw for the visited set after `step` steps of the episode.
CellOverlay planner_overlay(const RenderOptions& o, const EpisodeInput& in, std::shared_ptr<const Field> field) {
  const int steps = static_cast<int>(in.actions.size());
  if (o.step > steps) throw UsageError(fmt::format("--step {}: {} has {} steps", o.step, o.trajectory, steps));
  const EpisodeState state =
      replay(*field, std::span<const Action>(in.actions).first(static_cast<std::size_t>(std::max(o.step, 0))))
          .final_state;
  PlannerRegistry registry;
  register_builtin_planners(registry);
  std::unique_ptr<Planner> planner;
  try {
    planner = read_planner_file(o.planner_state, field, registry);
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
  const auto field = std::make_shared<const Field>(in.scenario);
  render::SceneFigure figure = render::episode_figure(*field, in.actions, in.planner);
  if (!o.overlay.empty()) {
    figure.scene.overlay = planner_overlay(o, in, field);
    figure.legend = render::scene_legend(figure.scene);
  }
  write_figure_png(o.output, figure, o.width, o.height);
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand(
      "render",
      "Draw a scenario, or a trajectory on its scenario, as a PNG picture in the style of the paper's Figure 6");
  sub->add_option("--scenario", o->scenario, "scenario file (farlab-scenario/1)");
  sub->add_option("--trajectory", o->trajectory,
                  "trajectory file (farlab-trajectory/1); carries its scenario, so --scenario may be left out");
  sub->add_option("--overlay", o->overlay,
                  "also draw the --planner-state planner's greedy action (policy) or value (value) in each cell")
      ->check(CLI::IsMember({"policy", "value"}));
  sub->add_option("--planner-state", o->planner_state,
                  "a trained planner, as train --save-planner writes it (planner.json), trained on this scenario");
  sub->add_option("--step", o->step,
                  "draw the overlay for the PoIs visited after this many steps of --trajectory (default 0: the "
                  "start, none visited)")
      ->check(CLI::Range(0, 1 << 30));
  sub->add_option("--width", o->width, "image width in pixels (default 1024)")->check(CLI::Range(64, 8192));
  sub->add_option("--height", o->height, "image height in pixels (default 1024)")->check(CLI::Range(64, 8192));
  sub->add_option("-o,--output", o->output, "PNG file to write")->required();
  sub->callback([o, &run] { run = [o] { return run_render(*o); }; });
}

}  // namespace farlab::headless
