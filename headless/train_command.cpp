#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <variant>

#include "headless/command.h"
#include "headless/interrupt_flag.h"
#include "headless/numeric_flags.h"
#include "headless/progress_bar.h"
#include "planners/machine_dependence.h"
#include "planners/oracle/oracle_objective.h"
#include "planners/planner_file.h"
#include "planners/registry.h"
#include "planners/training_curves.h"
#include "sim/atomic_write.h"
#include "sim/json_writer.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"

namespace farlab::headless {

namespace {

struct TrainOptions {
  std::string scenario;
  std::string planner = "qlearning";
  std::string preset;
  int episodes = 0;    // 0: the preset's
  double seconds = 0;  // 0: no limit
  std::uint64_t seed = 0;
  std::vector<std::string> settings;
  std::string out;
  bool save_planner = false;
  bool list = false;
  bool describe = false;
};

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

int list_planners(const PlannerRegistry& registry) {
  for (const PlannerInfo& p : registry.all()) {
    fmt::print("{:<10} {}\n{:<10} presets (default {}):\n", p.name, p.description, "", p.presets.front().name);
    for (const PlannerPreset& preset : p.presets) fmt::print("{:<12} {}: {}\n", "", preset.name, preset.description);
  }
  return 0;
}

// The values --planner, --preset and --set ask for.
PlannerValues resolve_values(const PlannerRegistry& registry, const TrainOptions& o) {
  PlannerValues values = [&] {
    try {
      return registry.at(o.planner).values(o.preset);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }();
  for (const std::string& s : o.settings) {
    try {
      values.set_assignment(s);
    } catch (const std::invalid_argument& e) {
      throw UsageError(fmt::format("--set {}", e.what()));  // "--set learning_rate: must be a number from 0 to 1"
    }
  }
  return values;
}

// The values as --describe prints them: what a run with these flags would train with.
nlohmann::ordered_json describe(const PlannerValues& values) {
  nlohmann::ordered_json j;
  j["planner"] = values.planner();
  j["preset"] = values.preset();
  j["values"] = values.to_json();
  return j;
}

// The greedy flight as a run folder holds it.
struct Flight {
  nlohmann::ordered_json metrics;  // metrics.json's, before the planner's summary
  Metrics summary;                 // the lone UAV's, or the fleet's as a whole
};

// Makes the run folder and writes a lone UAV's greedy episode, or a fleet's (SPEC section 10), as
// its trajectory.json.
template <class Record>
Flight write_flight(const std::filesystem::path& out, const Field& field, const Planner& planner,
                    const Record& episode) {
  const auto trajectory = make_trajectory(field, std::string(planner.name()), episode);
  std::filesystem::create_directories(out);
  write_trajectory_file(out / "trajectory.json", trajectory);
  return {metrics_to_json(trajectory.metrics, true, field.dynamic()), flight_metrics(trajectory.metrics)};
}

int run_train(const TrainOptions& o) {
  PlannerRegistry registry;
  register_builtin_planners(registry);
  if (o.list) return list_planners(registry);
  const PlannerValues values = resolve_values(registry, o);
  if (o.describe) {
    fmt::print("{}", to_file_text(describe(values)));
    return 0;
  }
  if (o.scenario.empty() || o.out.empty())
    throw UsageError("train needs --scenario FILE and --out DIR (or --list, or --describe)");
  namespace fs = std::filesystem;
  const fs::path out = o.out;
  // Missing folders are made after training, as `mkdir -p` would (README's `--out runs/q` in a
  // fresh clone); the nearest one that exists must be a folder.
  fs::path existing = out;
  while (!existing.empty() && !fs::exists(existing)) existing = existing.parent_path();
  if (!existing.empty() && !fs::is_directory(existing))
    throw UsageError(fmt::format("--out {}: {} is not a folder", o.out, existing.string()));

  const auto field = std::make_shared<const Field>(read_scenario_file(o.scenario));
  const std::unique_ptr<Planner> planner = registry.make(field, values, o.seed);

  std::optional<InterruptFlag> interrupted(std::in_place);
  std::stop_source stop;
  ProgressBar bar("episodes");
  const auto start = std::chrono::steady_clock::now();
  planner->train(
      {o.episodes, o.seconds},
      [&](const TrainingProgress& p) {
        if (interrupted->raised()) stop.request_stop();
        bar.update(p.episode, p.total_episodes,
                   p.last ? fmt::format("reward {:.3f}  PoIs {}", p.last->reward, p.last->visited) : "");
      },
      stop.get_token());
  bar.finish();
  interrupted.reset();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Flight flight = field->fleet_size() > 1 ? write_flight(out, *field, *planner, greedy_fleet_episode(*planner))
                                          : write_flight(out, *field, *planner, greedy_episode(*planner));
  write_file_atomically(out / "curves.csv", training_curves_csv(planner->records(), planner->extra_columns()));
  nlohmann::ordered_json& metrics = flight.metrics;
  const nlohmann::json summary = planner->summary();
  for (const auto& [key, value] : summary.items()) metrics[key] = value;
  write_file_atomically(out / "metrics.json", to_file_text(metrics));
  if (o.save_planner) write_file_atomically(out / "planner.json", planner_file_text(*planner));

  nlohmann::ordered_json run;
  run["format"] = "farlab-run/1";
  run["program"] = fmt::format("farlab-headless {}", FARLAB_VERSION);
  run["planner"] = planner->name();
  run["preset"] = planner->preset();
  run["parameters"] = planner->values().to_json();
  run["seed"] = o.seed;
  run["scenario"] = {{"file", o.scenario}, {"name", field->scenario().name}};
  run["budget"] = {{"episodes", o.episodes}, {"seconds", o.seconds}};
  run["episodes_trained"] = planner->records().size();
  run["stopped_early"] = stop.stop_requested();
  run["reproducibility"] = machine_dependence({o.episodes, o.seconds}, stop.stop_requested());
  run["started_at"] = utc_now();
  run["wall_seconds"] = wall;
  write_file_atomically(out / "run.json", to_file_text(run));

  const Metrics& m = flight.summary;
  fmt::print(
      "{} ({}) on {}: CR {:.3f}  SR {:.3f}  EC {:.3f}  steps {}  returned {}  reward {:.4f}  [{:.2f} s, {} "
      "episodes{}]\n",
      planner->name(), planner->preset(), field->scenario().name, m.coverage, m.safety, m.energy, m.steps,
      m.returned ? "yes" : "no", m.reward, wall, planner->records().size(),
      stop.stop_requested() ? ", stopped early" : "");
  if (planner->name() == "oracle") {
    fmt::print("  ({})\n", kOracleObjective);
    // SPEC section 11: planned with the fire's realisation, which no crew knows.
    if (field->dynamic() && std::get<bool>(planner->values().value("forecast")))
      fmt::print("  (the clairvoyant ceiling: planned with this realisation of the spreading fire)\n");
  }
  return 0;
}

}  // namespace

void add_train_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* sub = app.add_subcommand(
      "train",
      "Train a planner on a scenario and write a run folder: trajectory.json, curves.csv, metrics.json, "
      "run.json; Ctrl-C stops early and keeps what was learned");
  sub->add_option(
      "--scenario", o->scenario,
      "scenario file (farlab-scenario/1, /2 or /3: a fleet flies the planner's greedy policy, SPEC section 10)");
  sub->add_option("--planner", o->planner, "planner name (see --list; default qlearning)");
  sub->add_option("--preset", o->preset, "the planner's preset (default: its first)");
  add_number_flag(*sub, "--episodes", o->episodes, "training episodes (default: the preset's)", IntegerRange<int>{1});
  add_number_flag(*sub, "--seconds", o->seconds, "stop after this much training time (default: no limit)",
                  RealRange{.min = 0, .above = true});
  add_number_flag(*sub, "--seed", o->seed, "random seed of the planner (default 0)", kSeeds);
  sub->add_option("--set", o->settings, "set a parameter, NAME=VALUE (repeatable)");
  sub->add_option("--out", o->out, "run folder to write (created, with its parents, if missing)");
  sub->add_flag("--save-planner", o->save_planner, "also write planner.json, the trained planner (may be large)");
  sub->add_flag("--list", o->list,
                "list the planners and their presets, each with what it adds to the paper's algorithm");
  sub->add_flag("--describe", o->describe,
                "print the parameters --planner, --preset and --set resolve to, as JSON, and train nothing "
                "(needs no --scenario)");
  sub->callback([o, &run] { run = [o] { return run_train(*o); }; });
}

}  // namespace farlab::headless
