#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/episode_record.h"
#include "sim/fleet_record.h"

namespace farlab::headless {

// What render and video draw: a field and, from a trajectory file, the planner's episode.
// A lone UAV's episode is in `episode`; a fleet's (field->fleet_size() > 1, a farlab-trajectory/3
// file or a farlab-scenario/3 one) in `fleet`, `episode` then holding only the start of the
// scenario as a lone UAV would fly it, so that a drawing of `episode` shows the field.
struct EpisodeInput {
  std::shared_ptr<const Field> field;
  std::string planner;
  EpisodeRecord episode;  // replayed once from the file; without a trajectory, no steps
  FleetRecord fleet;      // a fleet's, likewise; empty (no states) for a lone UAV

  bool is_fleet() const { return field->fleet_size() > 1; }
  // Joint steps for a fleet, steps for a lone UAV.
  int steps() const { return is_fleet() ? fleet.steps() : episode.steps(); }
  // The state after `step` steps as a lone UAV sees it: UAV 0's view for a fleet (the fire, the
  // PoIs and the tick are every UAV's).
  EpisodeState state(int step) const { return is_fleet() ? fleet.states[step].view(0) : episode.states[step]; }
};

// Reads --scenario and/or --trajectory (either may be empty, not both). A trajectory must agree
// with the replay of its actions, and with --scenario when both are given; otherwise UsageError
// or FileError: the picture would show something else than the file says.
EpisodeInput read_episode_input(const std::string& scenario_path, const std::string& trajectory_path);

// Checks an image output before any work: writable (check_output_path) and named *.png.
void check_png_output(std::string_view flag, const std::filesystem::path& path);

}  // namespace farlab::headless
