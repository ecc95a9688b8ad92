#include "headless/command.h"

namespace farlab::headless {

void add_train_command(CLI::App& app, CommandRun& run) {
  CLI::App* sub = app.add_subcommand("train", "Train a planner on a scenario and write a run folder");
  sub->callback([&run] { run = [] { return 1; }; });
}

}  // namespace farlab::headless
