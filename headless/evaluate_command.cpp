#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "headless/command.h"
#include "sim/json_writer.h"
#include "sim/trajectory_file.h"

namespace farlab::headless {

namespace {

int run_evaluate(const std::string& path) {
  const Trajectory t = read_trajectory_file(path);
  const Field field(t.scenario);
  const Replay r = replay(field, t.actions);
  std::cout << to_file_text(metrics_to_json(r.metrics, true));
  const auto disagreements = trajectory_disagreements(t, r);
  for (const std::string& d : disagreements) fmt::print(stderr, "{}: {}\n", path, d);
  if (!disagreements.empty())
    fmt::print(stderr, "farlab-headless: {}: the file disagrees with the replay of its actions\n", path);
  return disagreements.empty() ? 0 : 1;
}

}  // namespace

void add_evaluate_command(CLI::App& app, CommandRun& run) {
  auto path = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "evaluate",
      "Replay a trajectory file's actions on its scenario and print the metrics as JSON; exit 1 when "
      "the file's cells or metrics disagree with the replay");
  sub->add_option("--trajectory", *path, "trajectory file (farlab-trajectory/1 or /2)")->required();
  sub->callback([path, &run] { run = [path] { return run_evaluate(*path); }; });
}

}  // namespace farlab::headless
