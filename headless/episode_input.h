#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/episode_record.h"

namespace farlab::headless {

// What render and video draw: a field and, from a trajectory file, the planner's episode.
struct EpisodeInput {
  std::shared_ptr<const Field> field;
  std::string planner;
  EpisodeRecord episode;  // replayed once from the file; without a trajectory, no steps
};

// Reads --scenario and/or --trajectory (either may be empty, not both). A trajectory must agree
// with the replay of its actions, and with --scenario when both are given; otherwise UsageError
// or FileError: the picture would show something else than the file says.
EpisodeInput read_episode_input(const std::string& scenario_path, const std::string& trajectory_path);

// Checks an image output before any work: writable (check_output_path) and named *.png.
void check_png_output(std::string_view flag, const std::filesystem::path& path);

}  // namespace farlab::headless
