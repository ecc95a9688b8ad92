#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scenario.h"

namespace farlab::headless {

// What render and video draw: a scenario and, from a trajectory file, the planner's actions.
struct EpisodeInput {
  Scenario scenario;
  std::string planner;
  std::vector<Action> actions;  // empty without a trajectory
};

// Reads --scenario and/or --trajectory (either may be empty, not both). A trajectory must agree
// with the replay of its actions, and with --scenario when both are given; otherwise UsageError
// or FileError: the picture would show something else than the file says.
EpisodeInput read_episode_input(const std::string& scenario_path, const std::string& trajectory_path);

// Checks an image output before any work: writable (check_output_path) and named *.png.
void check_png_output(std::string_view flag, const std::filesystem::path& path);

}  // namespace farlab::headless
