#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>

namespace farlab::headless {

// Bad flags or input the user can fix: one line on stderr, exit status 2 (SPEC section 6).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What a subcommand runs once its flags are parsed; returns the exit status.
using CommandRun = std::function<int()>;

// Each subcommand adds itself to the program and sets `run` when it is the one chosen.
void add_generate_command(CLI::App& app, CommandRun& run);
void add_evaluate_command(CLI::App& app, CommandRun& run);
void add_bench_command(CLI::App& app, CommandRun& run);
void add_demo_command(CLI::App& app, CommandRun& run);
void add_train_command(CLI::App& app, CommandRun& run);
void add_render_command(CLI::App& app, CommandRun& run);
void add_video_command(CLI::App& app, CommandRun& run);
void add_plot_command(CLI::App& app, CommandRun& run);
void add_experiment_command(CLI::App& app, CommandRun& run);
void add_forecast_command(CLI::App& app, CommandRun& run);
void add_front_command(CLI::App& app, CommandRun& run);
void add_learning_speed_command(CLI::App& app, CommandRun& run);
void add_train_generalist_command(CLI::App& app, CommandRun& run);
// import and export: maps to scenarios and back.
void add_map_commands(CLI::App& app, CommandRun& run);
// farlab-headless's command line: its name, --version, one subcommand required, every
// subcommand above; main() parses it, tests walk it to find every flag.
void build_program(CLI::App& app, CommandRun& run);

}  // namespace farlab::headless
