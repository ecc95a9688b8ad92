#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <variant>

#include "headless/command.h"
#include "headless/episode_input.h"
#include "headless/numeric_flags.h"
#include "render/curves_figure.h"
#include "render/offscreen_renderer.h"
#include "render/png_file.h"
#include "render/results_figure.h"
#include "sim/trajectory_file.h"

namespace farlab::headless {

namespace {

struct PlotOptions {
  std::string curves;
  std::string results;
  int width = 0;  // 0: by the figure
  int height = 0;
  std::string output;
};

// "Training of PLANNER on SCENARIO" when the run's trajectory.json sits beside curves.csv (as
// train writes them), else the run folder's name: curves.csv itself names neither.
std::string curves_title(const std::filesystem::path& curves) {
  const std::filesystem::path folder = curves.parent_path();
  try {
    return std::visit([](const auto& t) { return fmt::format("Training of {} on {}", t.planner, t.scenario.name); },
                      read_any_trajectory_file(folder / "trajectory.json"));
  } catch (const std::exception&) {
  }
  const std::string name = std::filesystem::absolute(folder).lexically_normal().filename().string();
  return name.empty() ? "Training" : "Training: " + name;
}

render::Image draw(int width, int height, float label_px, const render::DrawFrame& frame) {
  render::OffscreenRenderer renderer(width, height, label_px);
  if (!renderer.font_warning().empty()) fmt::print(stderr, "farlab-headless: warning: {}\n", renderer.font_warning());
  return renderer.render(frame);
}

int run_plot(const PlotOptions& o) {
  if (o.curves.empty() == o.results.empty()) throw UsageError("give either --curves FILE or --results FILE");
  check_png_output("--output", o.output);
  if (!o.curves.empty()) {
    const render::CurveTable table = render::read_curves_file(o.curves);
    const std::string title = curves_title(o.curves);
    const render::Image image = draw(o.width ? o.width : 1600, o.height ? o.height : 1200, 0,
                                     [&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
                                       render::draw_curves_figure(dl, ImVec2(0, 0), size, table, title, fonts, false);
                                     });
    render::write_png_file(o.output, image);
    return 0;
  }
  const render::ResultsSummary summary = render::read_results_file(o.results);
  for (const std::string& w : summary.warnings) fmt::print(stderr, "farlab-headless: warning: {}\n", w);
  std::size_t groups = 0;
  for (std::size_t i = 0; i < summary.rows.size(); ++i)
    groups += i == 0 || summary.rows[i].group != summary.rows[i - 1].group;
  const int width = o.width ? o.width : 1800;
  const int height = o.height ? o.height : static_cast<int>(180 + 560 * groups);
  // Text sized for one preset's row of charts, however many rows are stacked.
  const float label_px = render::label_px_for(width, std::min(height, 740));
  const render::Image image =
      draw(width, height, label_px, [&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
        render::draw_results_figure(dl, ImVec2(0, 0), size, summary.rows, render::paper_charts(summary.rows), fonts,
                                    false);
      });
  render::write_png_file(o.output, image);
  return 0;
}

}  // namespace

void add_plot_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* sub = app.add_subcommand(
      "plot",
      "Chart training curves (the paper's Figures 2-5, 2x2) or experiment results (Figures 7-9: CR, SR, EC per "
      "planner and configuration) as a PNG");
  sub->add_option("--curves", o->curves, "curves.csv of a training run (episode,steps,collisions,reward,visited,...)");
  sub->add_option("--results", o->results, "results.jsonl of an experiment: one JSON object per finished job");
  add_number_flag(*sub, "--width", o->width, "image width in pixels (default 1600 for curves, 1800 for results)",
                  kImageSides);
  add_number_flag(*sub, "--height", o->height,
                  "image height in pixels (default 1200 for curves; results: by the presets)", kImageSides);
  sub->add_option("-o,--output", o->output, "PNG file to write")->required();
  sub->callback([o, &run] { run = [o] { return run_plot(*o); }; });
}

}  // namespace farlab::headless
