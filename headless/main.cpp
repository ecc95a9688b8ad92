#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "headless/command.h"
#include "sim/file_error.h"

int main(int argc, char** argv) {
  using namespace farlab::headless;
  CLI::App app{"farlab-headless: fire-and-rescue UAV path planning without a window", "farlab-headless"};
  app.set_version_flag("--version", FARLAB_VERSION);
  app.require_subcommand(1);
  CommandRun run;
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
  try {
    app.parse(argc, argv);
    return run();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    fmt::print(stderr, "farlab-headless: {} (see --help)\n", e.what());
    return 2;
  } catch (const UsageError& e) {
    fmt::print(stderr, "farlab-headless: {}\n", e.what());
    return 2;
  } catch (const farlab::FileError& e) {
    fmt::print(stderr, "farlab-headless: {}\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "farlab-headless: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "farlab-headless: {}\n", e.what());
    return 1;
  }
}
