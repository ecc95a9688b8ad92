#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "experiment/budget.h"
#include "experiment/job.h"
#include "planners/registry.h"

namespace farlab::experiment {

// A planner run with one of its presets.
struct PlannerChoice {
  std::string planner;
  std::string preset;
  bool has_fresh_fire = false;  // the preset has a fresh_fire parameter: it can train on many fires
  friend bool operator==(const PlannerChoice& a, const PlannerChoice& b) {
    return a.planner == b.planner && a.preset == b.preset;
  }
};

// A user's scenario file, read.
struct ScenarioChoice {
  std::string file;  // the file's name inside the folder
  std::shared_ptr<const Scenario> scenario;
};

// What an experiment runs: every (field, seed, planner) of the grid.
struct ExperimentPlan {
  std::vector<const Preset*> presets;  // Table IV presets
  std::vector<int> pois;               // the configurations of those presets with these many PoIs; empty: all
  std::vector<ScenarioChoice> scenarios;
  std::vector<PlannerChoice> planners;
  BudgetTable budgets;
  std::uint64_t first_seed = 1;
  std::uint64_t last_seed = 50;
  // A dynamic experiment: every field's fire spreads so (the job's seed is the fire's), and each
  // planner trains on the field's realisation, on a fresh one every episode, or both (--fires).
  std::optional<Dynamics> dynamics;
  bool on_one_fire = true;
  bool on_fresh_fires = false;
  int unseen = 0;           // realisations each greedy policy is flown on after training
  bool shield = true;       // false: every policy flies without its way-home shield
  std::vector<int> fleets;  // the fleet sizes, each a set of rows; empty: the lone UAV

  // The configurations of a preset the plan runs.
  std::vector<Configuration> configurations(const Preset& preset) const;
};

// The jobs of a plan in the order of Table IV: presets, configurations (hardest first) or
// scenario files, seeds, planners.
std::vector<JobSpec> plan_jobs(const ExperimentPlan& plan);

// The same jobs in the order to run them: the largest fields first, so that the jobs still running
// at the end, when workers fall idle one by one, are short ones. Results do not depend on it.
std::vector<JobSpec> in_running_order(std::vector<JobSpec> jobs);

// --planners and --preset-of: each planner with its default preset, or with every preset
// --preset-of names for it (PLANNER=PRESET, repeatable). Throws std::invalid_argument naming an
// unknown planner or preset, a duplicate, or a --preset-of planner missing from --planners.
std::vector<PlannerChoice> choose_planners(const PlannerRegistry& registry, const std::vector<std::string>& planners,
                                           const std::vector<std::string>& preset_of);

// --seeds: "N" is 1..N (the seeds of `generate --seed`), "A-B" is A..B; throws std::invalid_argument.
std::pair<std::uint64_t, std::uint64_t> parse_seeds(const std::string& text);

// The scenario files of a folder (*.json), sorted by name; throws FileError for a file that does
// not read and std::invalid_argument for a folder without any.
std::vector<ScenarioChoice> read_scenario_folder(const std::filesystem::path& folder);

}  // namespace farlab::experiment
