#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "experiment/report.h"
#include "sim/dynamics.h"

namespace farlab::experiment {

// The unseen realisations of a dynamic experiment when --unseen is not given: issue 22's grid (20
// seeds x 20 realisations, 400 flights a row) puts a row's share of the ceiling within about 2 %,
// and the oracle's 20 timed plans per field take well under a second even on Forest12.
inline constexpr int kDefaultUnseen = 20;

// An experiment as the command line gives it (farlab-headless experiment --help).
struct ExperimentOptions {
  bool table4 = false;                 // the paper's grid: forest8, forest10, forest12, every configuration
  std::vector<std::string> presets;    // --presets: these presets only (implies the grid)
  std::vector<int> pois;               // --pois: the configurations with these many PoIs only
  std::string scenarios;               // --scenarios DIR: the *.json scenario files there, by name
  std::vector<std::string> planners;   // --planners; empty: every planner of the registry
  std::vector<std::string> preset_of;  // --preset-of PLANNER=PRESET, repeatable
  std::vector<std::string> budgets;    // --budget PLANNER[:PRESET]=EPISODES or =SECONDSs
  std::string seeds = "50";            // --seeds N (1..N) or A-B
  int jobs = 0;                        // worker threads per process; 0: every core
  std::string out;                     // --out DIR
  bool resume = false;
  // A dynamic experiment (SPEC section 7): every field's fire spreads so, the fire seed the job's.
  std::optional<Dynamics> dynamics;
  // --fires: train on a fresh fire each episode (SPEC section 11), the field's ("one"), or "both";
  // unset: fresh where the fire spreads, else one.
  std::optional<std::string> fires;
  // --unseen N: fly each greedy policy on N realisations it never saw, beside the clairvoyant
  // ceiling on each; none given: kDefaultUnseen with spreading fire, 0 without.
  std::optional<int> unseen;
  // --no-shield: fly every policy without its way-home shield (SPEC section 11), to measure it.
  bool shield = true;
  // --fleet K (repeatable, or a list): each fleet size a row set of its own, every job flying its
  // planner's greedy fleet episode on the field with that fleet (SPEC section 10); empty: the lone UAV.
  std::vector<int> fleets;
  std::string program = "farlab-headless";  // with its version: written into every line and the manifest
  std::string command_line;
};

// How the caller follows an experiment.
struct ExperimentHooks {
  std::stop_token stop;  // a stop (Ctrl-C) ends it: running jobs are dropped, finished lines kept
  // A job finished: `done` of `total` this session (called under a lock, one at a time).
  std::function<void(std::size_t done, std::size_t total)> progress;
  std::function<void(const std::string&)> warn;
  FigurePainter paint_figure;  // draws the report's figures; none: the report has no figures
};

struct ExperimentOutcome {
  bool worker = false;  // an MPI rank other than 0: it ran jobs, rank 0 reports
  std::size_t planned = 0;
  std::size_t already_done = 0;  // found in results.jsonl (--resume)
  std::size_t run = 0;           // finished this session
  bool interrupted = false;
  double wall_seconds = 0;
  std::optional<ReportOutcome> report;  // none when no job has finished yet
};

// Runs an experiment: plans its jobs, skips those results.jsonl already holds (--resume), runs
// the rest on `jobs` worker threads (and on the other processes of an MPI job), appends each
// finished job's line to DIR/results.jsonl, then writes the report and DIR/manifest.json.
// Throws std::invalid_argument for bad options (naming the flag), FileError for a bad
// results.jsonl, std::runtime_error when a job fails (after the report of what finished).
ExperimentOutcome run_experiment(const ExperimentOptions& options, const PlannerRegistry& registry,
                                 const ExperimentHooks& hooks);

}  // namespace farlab::experiment
