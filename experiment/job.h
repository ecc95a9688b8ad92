#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "planners/planner.h"
#include "sim/presets.h"
#include "sim/scenario.h"

namespace farlab::experiment {

// What names one job of an experiment: its field (a Table IV preset's configuration and seed,
// or a user's scenario file), its planner and the planner's preset. results.jsonl holds at most
// one line per identity; resume skips the identities it finds there.
struct JobIdentity {
  std::string preset;           // the scenario preset ("forest8"); empty for a scenario file
  Configuration configuration;  // preset jobs only
  std::string scenario_file;    // the file's name inside --scenarios DIR; empty for preset jobs
  std::uint64_t seed = 0;       // the field's seed (preset jobs) and always the planner's
  std::string planner;
  std::string planner_preset;  // always named, the default preset too
  bool fresh_fire = false;     // trained on a fresh realisation of the fire every episode
  bool shield = true;          // flown through the planner's way-home shield (its default); false: --no-shield
  // The field's fleet size (--fleet, SPEC section 10): the greedy flight is the planner's fleet
  // episode; 0: the lone UAV of an experiment without --fleet.
  int fleet = 0;

  // One line naming the job, e.g. "forest8 16-8-4 seed 3 qlearning (tuned)" ("... fleet of 2").
  std::string key() const;
  friend bool operator==(const JobIdentity&, const JobIdentity&) = default;
};

// Everything a process needs to run a job, on this machine or another.
struct JobSpec {
  JobIdentity id;
  std::shared_ptr<const Scenario> scenario;  // scenario-file jobs: the file's scenario
  TrainingBudget budget;
  // A dynamic experiment's fire (its seed is the job's), replacing the field's own; none: as drawn.
  std::optional<Dynamics> dynamics;
  int unseen = 0;  // the greedy policy is also flown on this many realisations it never saw
};

// The job's field: generated from (preset, configuration, seed) as `generate --preset P --pois N
// --seed S --fire-seed S` draws it with the job's dynamics, or the scenario file's (its fire
// replaced by the job's dynamics, if any, with the job's seed), flown by the job's fleet, if any.
Scenario job_scenario(const JobSpec& job);

// The job as plain JSON (the scenario embedded), to send to another process, and back; the
// reader throws std::invalid_argument on anything it did not write.
nlohmann::ordered_json job_to_json(const JobSpec& job);
JobSpec job_from_json(const nlohmann::json& json);

}  // namespace farlab::experiment
