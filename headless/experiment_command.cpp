#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <optional>
#include <thread>

#include "experiment/experiment.h"
#include "headless/command.h"
#include "headless/dynamics_flags.h"
#include "headless/interrupt_flag.h"
#include "headless/job_progress.h"
#include "headless/numeric_flags.h"
#include "headless/result_figure_png.h"
#include "sim/scenario.h"

namespace farlab::headless {

namespace {

struct ExperimentFlags {
  experiment::ExperimentOptions options;
  DynamicsRequest dynamics;
  std::string report;
};

// The command line as the shell passed it, for the manifest (quoted where a word needs it).
std::string command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string out, word;
  const auto flush = [&] {
    if (!out.empty()) out += ' ';
    const bool plain = !word.empty() && word.find_first_of(" \t\n'\"\\$`*?;&|<>()") == std::string::npos;
    out += plain ? word : "'" + word + "'";
    word.clear();
  };
  for (char c : all) c == '\0' ? flush() : word.push_back(c);
  if (!word.empty()) flush();
  return out.empty() ? "farlab-headless experiment" : out;
}

int run_report(const std::string& folder, const PlannerRegistry& registry) {
  const experiment::ReportOutcome report = experiment::write_report(folder, registry, result_figure_painter());
  for (const std::string& w : report.warnings) fmt::print(stderr, "farlab-headless: warning: {}\n", w);
  for (const auto& f : report.files) fmt::print("wrote {}\n", f.string());
  return 0;
}

int run_experiment(const ExperimentFlags& flags, const CLI::App& sub) {
  PlannerRegistry registry;
  register_builtin_planners(registry);
  if (!flags.report.empty()) {
    for (const CLI::Option* o : sub.get_options())
      if (o->count() > 0 && o->get_name() != "--report")
        throw UsageError(fmt::format("--report DIR stands alone: drop {}", o->get_name()));
    return run_report(flags.report, registry);
  }
  experiment::ExperimentOptions o = flags.options;
  o.dynamics = flagged_dynamics(flags.dynamics, 0);
  o.program = fmt::format("farlab-headless {}", FARLAB_VERSION);
  o.command_line = command_line();

  // Ctrl-C (or the SIGTERM a batch system or mpirun sends) stops the jobs at their next episode;
  // the jobs' threads report no progress of their own, so a watcher turns the flag into the stop.
  std::optional<InterruptFlag> interrupted(std::in_place, std::initializer_list<int>{SIGINT, SIGTERM});
  std::stop_source stop;
  std::jthread watcher([&stop, &interrupted](std::stop_token done) {
    while (!done.stop_requested() && !interrupted->raised()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (interrupted->raised()) stop.request_stop();
  });

  JobProgress bar;
  experiment::ExperimentHooks hooks;
  hooks.stop = stop.get_token();
  hooks.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  hooks.warn = [&bar](const std::string& w) { bar.message("farlab-headless: warning: " + w); };
  hooks.paint_figure = result_figure_painter();
  experiment::ExperimentOutcome outcome;
  try {
    outcome = experiment::run_experiment(o, registry, hooks);
  } catch (const std::invalid_argument& e) {
    bar.finish();
    throw UsageError(e.what());
  }
  bar.finish();
  watcher.request_stop();
  watcher.join();
  interrupted.reset();  // the report below is quick: Ctrl-C ends it at once
  if (outcome.worker) return 0;

  fmt::print("experiment: {} jobs planned, {} already in results.jsonl, {} run now in {:.1f} s\n", outcome.planned,
             outcome.already_done, outcome.run, outcome.wall_seconds);
  if (outcome.report) {
    for (const std::string& w : outcome.report->warnings) fmt::print(stderr, "farlab-headless: warning: {}\n", w);
    for (const auto& f : outcome.report->files) fmt::print("wrote {}\n", f.string());
  }
  if (outcome.interrupted) {
    fmt::print(stderr,
               "farlab-headless: interrupted: {} of {} jobs are in {}/results.jsonl; run the same command with "
               "--resume to finish\n",
               outcome.already_done + outcome.run, outcome.planned, o.out);
    return 1;
  }
  return 0;
}

}  // namespace

void add_experiment_command(CLI::App& app, CommandRun& run) {
  auto f = std::make_shared<ExperimentFlags>();
  experiment::ExperimentOptions& o = f->options;
  CLI::App* sub = app.add_subcommand(
      "experiment",
      "Reproduce Table IV and Figures 7-9: train and fly every planner on every field and seed, in parallel "
      "(and across MPI processes), appending one line per job to DIR/results.jsonl, then write table4.md, "
      "table4.csv, fig7-9.png and manifest.json; resumable after any stop");
  sub->add_flag("--table4", o.table4, "the paper's grid: forest8, forest10, forest12, each with its 3 configurations");
  sub->add_option("--presets", o.presets, "only these scenario presets, e.g. forest8,forest10 (implies the grid)")
      ->delimiter(',');
  add_number_flag(*sub, "--pois", o.pois, "only the configurations with these many PoIs, e.g. 16 or 16,8", kPoiCounts);
  sub->add_option("--scenarios", o.scenarios,
                  "run over the *.json scenario files in this folder, sorted by name (with or without the "
                  "grid); on them the seeds seed the planners only");
  sub->add_option("--planners", o.planners,
                  "planners to run, e.g. qlearning,ddqn,a2c,ga,oracle (default: every planner)")
      ->delimiter(',');
  sub->add_option("--preset-of", o.preset_of,
                  "PLANNER=PRESET: run that preset of the planner instead of its default; repeat to run several "
                  "presets of one planner (qlearning=tuned --preset-of qlearning=paper)")
      ->delimiter(',');
  sub->add_option("--budget", o.budgets,
                  "PLANNER=EPISODES (ga: generations) or PLANNER=SECONDSs, e.g. qlearning=200000, ddqn=60s; "
                  "PLANNER:PRESET=... for one preset; give both (two flags) to stop at whichever comes first; "
                  "default: each preset's own. A budget in seconds makes results depend on the machine")
      ->delimiter(',');
  sub->add_option("--seeds", o.seeds,
                  "N: seeds 1..N (default 50, as the paper); A-B: seeds A..B. Seed s draws the field as "
                  "`generate --seed s` and seeds the planner");
  add_number_flag(*sub, "--jobs", o.jobs, "worker threads per process, one job each (default: every core)",
                  IntegerRange<int>{0, 4096});
  sub->add_option("--out", o.out, "the experiment's folder (created, with its parents, if missing)");
  sub->add_flag("--resume", o.resume,
                "continue the experiment in --out: skip the jobs results.jsonl holds, drop a line cut short");
  add_dynamics_flags(*sub, f->dynamics, nullptr);
  const char* fire = kDynamicsGroup;
  sub->add_option("--fires", o.fires,
                  "with spreading fire: train each planner on a fresh realisation every episode (fresh, the default: "
                  "planners with a fresh_fire parameter, SPEC section 11), on the field's own (one; its seed is the "
                  "job's), or both")
      ->group(fire);
  add_number_flag(*sub, "--unseen", o.unseen,
                  fmt::format("with spreading fire: also fly each greedy policy closed-loop on N realisations "
                              "it never saw (fire seeds s + 1 ... s + N), and the clairvoyant ceiling (the oracle "
                              "planned on each) there: the report's leading table (default {}; 0: none)",
                              experiment::kDefaultUnseen),
                  IntegerRange<int>{0})
      ->group(fire);
  sub->add_flag(
         "--no-shield", [&o](std::int64_t) { o.shield = false; },
         "with spreading fire: fly every policy without its way-home shield (the planners' shield "
         "parameter), to measure what the shield is worth; results go in their own --out")
      ->group(fire);
  add_number_flag(*sub, "--fleet", o.fleets,
                  "fly fleets of K UAVs (SPEC section 10), each size a set of rows of its own: every job flies its "
                  "planner's greedy fleet episode (repeatable, or a list: 1,2,3); the report's fleet.md, fleet.csv "
                  "and fleet_*.png set the sizes side by side. Default: the lone UAV",
                  IntegerRange<int>{1, kMaxFleet});
  sub->add_option("--report", f->report,
                  "only (re)write the report of the experiment in this folder from its results.jsonl (safe while "
                  "it runs)");
  sub->callback([f, sub, &run] { run = [f, sub] { return run_experiment(*f, *sub); }; });
}

}  // namespace farlab::headless
