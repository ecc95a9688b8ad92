#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string_view>
#include <utility>

#include "headless/command.h"
#include "headless/field_text.h"
#include "headless/figure_png.h"
#include "headless/numeric_flags.h"
#include "headless/progress_bar.h"
#include "planners/oracle/oracle_objective.h"
#include "planners/registry.h"
#include "sim/field_check.h"
#include "sim/generation.h"
#include "sim/scenario_file.h"
#include "sim/trajectory.h"
#include "sim/trajectory_file.h"

namespace farlab::headless {

namespace {

struct DemoOptions {
  int pois = 16;
  std::uint64_t seed = 1;
  std::string out = "farlab-demo";
};

std::string rescue_text(const std::optional<double>& step) { return step ? fmt::format("{:.1f}", *step) : "-"; }

void print_metrics(std::string_view who, const Metrics& m) {
  fmt::print("{:<18} CR {:.3f}  SR {:.3f}  EC {:.3f}  steps {:>3}  collisions {}  returned {:<3}  reward {:.4f}\n", who,
             m.coverage, m.safety, m.energy, m.steps, m.collisions, m.returned ? "yes" : "no", m.reward);
}

// Checked before any work, as train checks its --out: a bad folder is found before training, not after.
std::filesystem::path demo_folder(const std::string& out) {
  namespace fs = std::filesystem;
  const fs::path folder = out;
  const fs::path parent = folder.has_parent_path() ? folder.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw UsageError(fmt::format("--out {}: folder {} does not exist", out, parent.string()));
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    throw UsageError(fmt::format("--out {}: is not a folder", out));
  return folder;
}

// How to type this program from the current folder: its bare name when PATH finds it (installed),
// else its path, relative when below this folder. After scripts/lab in a fresh clone that is
// build/headless/farlab-headless, which is not on PATH.
std::string program_to_type() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "farlab-headless";
  const std::string name = self.filename().string();
  std::string_view dirs = std::getenv("PATH") ? std::getenv("PATH") : "";
  while (!dirs.empty()) {
    const std::size_t colon = std::min(dirs.find(':'), dirs.size());
    const fs::path dir(dirs.substr(0, colon));
    dirs.remove_prefix(std::min(colon + 1, dirs.size()));
    if (!dir.empty() && fs::equivalent(dir / name, self, ec)) return name;
  }
  const fs::path relative = self.lexically_relative(fs::current_path(ec));
  std::string typed = relative.empty() || *relative.begin() == ".." ? self.string()
                      : relative.has_parent_path()                  ? relative.string()
                                                                    : "./" + relative.string();
  const bool plain = std::all_of(typed.begin(), typed.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("/._-+").find(c) != std::string_view::npos;
  });
  return plain ? typed : "'" + typed + "'";
}

// What a user without a display gets from scripts/lab: the paper's method trained on a Table IV
// field in a few seconds, its greedy flight against the oracle's, and the episode as Figure 6.
int run_demo(const DemoOptions& o) {
  const Preset& forest8 = *find_preset("forest8");
  const auto row = find_configuration(forest8, o.pois);
  if (!row) throw UsageError(fmt::format("--pois {}: forest8 has configurations with 16, 8 or 4 PoIs", o.pois));
  const std::filesystem::path out = demo_folder(o.out);
  const auto field = std::make_shared<const Field>(generate_preset_scenario(forest8, *row, o.seed));

  PlannerRegistry registry;
  register_builtin_planners(registry);
  const std::unique_ptr<Planner> qlearning = registry.make("qlearning", field, o.seed, "tuned");
  fmt::print("{}: {}x{}, {} PoIs ({} HR, {} MR, {} LR), {} fires, {} obstacles\n", field->scenario().name,
             field->width(), field->height(), field->poi_count(), field->count(Risk::High),
             field->count(Risk::Moderate), field->count(Risk::Low), field->scenario().fires.size(),
             field->scenario().obstacles.size());
  fmt::print("training Q-learning (tuned preset, seed {})...\n", o.seed);
  ProgressBar bar("episodes");
  qlearning->train({},
                   [&](const TrainingProgress& p) {
                     bar.update(p.episode, p.total_episodes, p.last ? fmt::format("PoIs {}", p.last->visited) : "");
                   },
                   {});
  bar.finish();
  const EpisodeRecord episode = greedy_episode(*qlearning);
  const Trajectory flown = make_trajectory(*field, "qlearning", episode);
  const std::unique_ptr<Planner> oracle = registry.make("oracle", field, o.seed);
  oracle->train({}, {}, {});
  const Metrics oracle_metrics = greedy_episode(*oracle).metrics;

  fmt::print("\n{}\n", field_text(*field, flown.cells, isatty(STDOUT_FILENO) != 0));
  fmt::print("B base  F fire  # obstacle  H/M/L PoI at high/moderate/low risk  * flown by Q-learning\n\n");
  const auto issues = check_field(field->scenario());
  fmt::print("field check: {}\n", issues.empty() ? "every PoI can be reached and brought home" : "");
  for (const FieldIssue& i : issues) fmt::print("  {}\n", i.message);
  print_metrics("qlearning (tuned)", flown.metrics);
  print_metrics(oracle->summary().value("exact", false) ? "oracle (exact)" : "oracle", oracle_metrics);
  fmt::print("  ({})\n", kOracleObjective);
  const Metrics& m = flown.metrics;
  fmt::print("mean rescue step: HR {}  MR {}  LR {}\n\n", rescue_text(m.rescue_step[0]), rescue_text(m.rescue_step[1]),
             rescue_text(m.rescue_step[2]));

  std::filesystem::create_directories(out);
  const std::string scenario = (out / "field.json").string(), trajectory = (out / "trajectory.json").string(),
                    figure = (out / "figure6.png").string(), run = (out / "run").string();
  write_scenario_file(scenario, field->scenario());
  write_trajectory_file(trajectory, flown);
  write_figure_png(figure, render::episode_figure(*field, episode, "qlearning"), 1024, 1024);
  const std::pair<const std::string*, const char*> wrote[] = {
      {&scenario, "the field"}, {&trajectory, "Q-learning's greedy episode"}, {&figure, "the episode as in Figure 6"}};
  const std::size_t width = std::max({scenario.size(), trajectory.size(), figure.size()});
  for (const auto& [file, what] : wrote) fmt::print("wrote {:<{}}  {}\n", *file, width, what);
  const std::string program = program_to_type();
  fmt::print("\nlook further:\n");
  fmt::print("  {} video --trajectory {} -o {}\n", program, trajectory, (out / "episode.mp4").string());
  fmt::print("  {} train --scenario {} --save-planner --out {}\n", program, scenario, run);
  fmt::print("  {} plot --curves {}/curves.csv -o {}\n", program, run, (out / "curves.png").string());
  fmt::print("  {0} render --trajectory {1}/trajectory.json --planner-state {1}/planner.json --overlay policy -o {2}\n",
             program, run, (out / "policy.png").string());
  return 0;
}

}  // namespace

void add_demo_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* sub = app.add_subcommand(
      "demo",
      "Train Q-learning on a generated Forest8 field, compare its flight with the oracle's, and write the field, "
      "the flight and its Figure 6-style picture into a folder");
  add_number_flag(*sub, "--pois", o->pois, "16, 8 or 4 (the Forest8 rows; default 16)", kPoiCounts);
  add_number_flag(*sub, "--seed", o->seed, "random seed for the field and the planners (default 1)", kSeeds);
  sub->add_option("--out", o->out, "folder to write into (created if missing; default farlab-demo)");
  sub->callback([o, &run] { run = [o] { return run_demo(*o); }; });
}

}  // namespace farlab::headless
