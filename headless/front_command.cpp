#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <memory>

#include "headless/command.h"
#include "headless/figure_png.h"
#include "planners/front/field_front.h"
#include "planners/front/front_file.h"
#include "render/front_figure.h"
#include "render/png_file.h"
#include "sim/episode_record.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"

namespace farlab::headless {

namespace {

namespace fs = std::filesystem;

constexpr int kFigureWidth = 1600, kFigureHeight = 760;

struct FrontOptions {
  std::string scenario;
  std::vector<std::string> trajectories;
  std::string output;
};

// The output folder, checked before any work: its parent must exist, and it must be a folder
// if it does.
fs::path front_folder(const std::string& out) {
  const fs::path folder = out;
  const fs::path parent = folder.has_parent_path() ? folder.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw UsageError(fmt::format("-o {}: folder {} does not exist", out, parent.string()));
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    throw UsageError(fmt::format("-o {}: is not a folder", out));
  return folder;
}

// A trajectory flown on the scenario, agreeing with the replay of its actions.
PlacedFlight read_flight(const std::string& path, const Field& field, const std::string& scenario_path) {
  Trajectory t = read_trajectory_file(path);
  if (!(t.scenario == field.scenario()))
    throw UsageError(fmt::format("--trajectory {}: flown on scenario \"{}\", which differs from --scenario {}", path,
                                 t.scenario.name, scenario_path));
  const EpisodeRecord record = replay(field, t.actions);
  const auto disagreements = trajectory_disagreements(t, record);
  if (!disagreements.empty())
    throw UsageError(
        fmt::format("--trajectory {}: disagrees with the replay of its actions ({})", path, disagreements.front()));
  PlacedFlight f;
  f.trajectory = path;
  f.planner = std::move(t.planner);
  f.placement.point = objective_point(record);
  return f;
}

render::ObjectiveValues values_of(const ObjectivePoint& p) { return {p.coverage, p.energy, p.hr_first()}; }

// The figure's flights, each labelled by its planner, or its file where planners repeat or are unnamed.
render::FrontPoints figure_points(const Scenario& scenario, const ExactFront& front, const FrontSpace& space,
                                  const std::vector<PlacedFlight>& flights) {
  render::FrontPoints p;
  p.title = fmt::format("The exact front of {} ({} points)", scenario.name, front.points.size());
  p.hr_objective = space.hr_objective;
  for (const FrontPoint& f : front.points) p.front.push_back(values_of(f.point));
  std::map<std::string, int> uses;
  for (const PlacedFlight& f : flights) ++uses[f.planner];
  for (const PlacedFlight& f : flights) {
    const std::string stem = fs::path(f.trajectory).stem().string();
    std::string label = f.planner.empty() || uses[f.planner] > 1 ? stem : f.planner;
    if (f.placement.hypervolume_ratio) label += fmt::format(" {:.3f}", *f.placement.hypervolume_ratio);
    if (f.placement.standing == FrontStanding::NotLanded) label += " (no landing)";
    p.flights.push_back({values_of(f.placement.point), label, f.placement.standing == FrontStanding::OnFront});
  }
  return p;
}

int run_front(const FrontOptions& o) {
  const fs::path folder = front_folder(o.output);
  const Field field(read_scenario_file(o.scenario));
  std::vector<PlacedFlight> flights;
  for (const std::string& path : o.trajectories) flights.push_back(read_flight(path, field, o.scenario));
  FieldFront measured;
  try {
    measured = field_front(field);
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("--scenario {}: {}", o.scenario, e.what()));
  }
  const auto& [front, space, volume] = measured;
  for (PlacedFlight& f : flights) f.placement = place_flight(front, space, volume, f.placement.point);

  // Everything is known good before the first file is written; the picture is drawn first, so
  // that a failing renderer leaves no front.json without its front.png.
  const render::FrontPoints figure = figure_points(field.scenario(), front, space, flights);
  const std::unique_ptr<render::OffscreenRenderer> renderer = make_offscreen_renderer(kFigureWidth, kFigureHeight);
  const render::Image& image = renderer->render([&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
    render::draw_front_figure(dl, ImVec2(0, 0), size, figure, fonts);
  });
  fs::create_directories(folder);
  write_front_file(folder / "front.json", field.scenario(), front, space, volume, flights);
  render::write_png_file(folder / "front.png", image);
  return 0;
}

}  // namespace

void add_front_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<FrontOptions>();
  CLI::App* sub = app.add_subcommand(
      "front",
      "The exact front of a static field (SPEC section 12): the (CR, EC, hr_first) of landing flights no other "
      "dominates, for up to 16 reachable PoIs; writes DIR/front.json (farlab-front/1) with one flight per point, "
      "the hypervolume and each given flight's place, and DIR/front.png");
  sub->add_option("--scenario", o->scenario, "scenario file of a static field")->required();
  sub->add_option("--trajectory", o->trajectories,
                  "trajectory file flown on that scenario, placed on the front (repeatable)");
  sub->add_option("-o,--output", o->output, "folder to write front.json and front.png into (made if missing)")
      ->required();
  sub->callback([o, &run] { run = [o] { return run_front(*o); }; });
}

}  // namespace farlab::headless
