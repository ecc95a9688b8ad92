#include "headless/command.h"

namespace farlab::headless {

void add_commands(CLI::App& app, CommandRun& run) {
  add_generate_command(app, run);
  add_evaluate_command(app, run);
  add_bench_command(app, run);
  add_demo_command(app, run);
  add_train_command(app, run);
  add_render_command(app, run);
  add_video_command(app, run);
  add_plot_command(app, run);
  add_experiment_command(app, run);
  add_map_commands(app, run);
}

}  // namespace farlab::headless
