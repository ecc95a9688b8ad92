#include "headless/episode_input.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <variant>

#include "headless/command.h"
#include "headless/output_path.h"
#include "sim/field.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"

namespace farlab::headless {

namespace {

// Keeps the replay of a lone UAV's file, or of a fleet's (EpisodeInput says what `episode` then holds).
void keep(EpisodeInput& in, EpisodeRecord replayed) { in.episode = std::move(replayed); }
void keep(EpisodeInput& in, FleetRecord replayed) {
  in.fleet = std::move(replayed);
  in.episode = replay(*in.field, {});
}

}  // namespace

EpisodeInput read_episode_input(const std::string& scenario_path, const std::string& trajectory_path) {
  if (scenario_path.empty() && trajectory_path.empty()) throw UsageError("give --scenario FILE or --trajectory FILE");
  EpisodeInput in;
  if (trajectory_path.empty()) {
    in.field = std::make_shared<const Field>(read_scenario_file(scenario_path));
    in.episode = replay(*in.field, {});
    if (in.is_fleet()) in.fleet = replay_fleet(*in.field, {});
    return in;
  }
  std::visit(
      [&](auto&& t) {
        if (!scenario_path.empty() && !(t.scenario == read_scenario_file(scenario_path)))
          throw UsageError(fmt::format("--trajectory {}: flown on scenario \"{}\", which differs from --scenario {}",
                                       trajectory_path, t.scenario.name, scenario_path));
        in.field = std::make_shared<const Field>(t.scenario);
        auto replayed = replay_trajectory(*in.field, t);
        const auto lines = trajectory_disagreements(t, replayed);
        if (!lines.empty())
          throw UsageError(
              fmt::format("{}: disagrees with the replay of its actions ({})", trajectory_path, lines.front()));
        keep(in, std::move(replayed));
        in.planner = std::move(t.planner);
      },
      read_any_trajectory_file(trajectory_path));
  return in;
}

void check_png_output(std::string_view flag, const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".png")
    throw UsageError(fmt::format("{} {}: the image is written as PNG: name it *.png", flag, path.string()));
  check_output_path(flag, path);
}

}  // namespace farlab::headless
