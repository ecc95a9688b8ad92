#include <fmt/format.h>

#include <memory>

#include "headless/command.h"
#include "headless/episode_input.h"
#include "render/offscreen_renderer.h"
#include "render/png_file.h"
#include "render/scene_figure.h"

namespace farlab::headless {

namespace {

struct RenderOptions {
  std::string scenario;
  std::string trajectory;
  std::string overlay;
  int width = 1024;
  int height = 1024;
  std::string output;
};

int run_render(const RenderOptions& o) {
  // Overlays come from a trained planner's inspect(); no command saves one yet.
  if (!o.overlay.empty()) throw UsageError(fmt::format("--overlay {}: needs a trained planner (see train)", o.overlay));
  check_png_output("--output", o.output);
  const EpisodeInput in = read_episode_input(o.scenario, o.trajectory);
  const Field field(in.scenario);
  const render::SceneFigure figure = render::episode_figure(field, in.actions, in.planner);
  render::OffscreenRenderer renderer(o.width, o.height);
  if (!renderer.font_warning().empty()) fmt::print(stderr, "farlab-headless: warning: {}\n", renderer.font_warning());
  const render::Image& image = renderer.render([&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
    render::draw_scene_figure(dl, ImVec2(0, 0), size, figure, fonts, false);  // cleared to paper
  });
  render::write_png_file(o.output, image);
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
                  "draw a trained planner's greedy actions (policy) or values (value); not yet: needs a "
                  "saved trained planner, which render cannot read yet")
      ->check(CLI::IsMember({"policy", "value"}));
  sub->add_option("--width", o->width, "image width in pixels (default 1024)")->check(CLI::Range(64, 8192));
  sub->add_option("--height", o->height, "image height in pixels (default 1024)")->check(CLI::Range(64, 8192));
  sub->add_option("-o,--output", o->output, "PNG file to write")->required();
  sub->callback([o, &run] { run = [o] { return run_render(*o); }; });
}

}  // namespace farlab::headless
