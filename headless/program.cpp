#include "headless/command.h"

namespace farlab::headless {

void build_program(CLI::App& app, CommandRun& run) {
  app.name("farlab-headless");
  app.description("farlab-headless: fire-and-rescue UAV path planning without a window");
  app.set_version_flag("--version", FARLAB_VERSION);
  app.require_subcommand(1);
  add_generate_command(app, run);
  add_evaluate_command(app, run);
  add_bench_command(app, run);
  add_demo_command(app, run);
  add_train_command(app, run);
  add_render_command(app, run);
  add_video_command(app, run);
  add_plot_command(app, run);
  add_experiment_command(app, run);
  add_forecast_command(app, run);
  add_front_command(app, run);
  add_learning_speed_command(app, run);
  add_train_generalist_command(app, run);
  add_map_commands(app, run);
}

}  // namespace farlab::headless
