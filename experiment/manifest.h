#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "experiment/plan.h"
#include "experiment/process_group.h"

namespace farlab::experiment {

// A planner preset as the experiment ran it: its budget and every parameter's value.
struct PlannerSetting {
  PlannerChoice choice;
  TrainingBudget budget;
  nlohmann::ordered_json parameters;
};

// One run of `experiment` on a folder (a first run, or a --resume).
struct Session {
  std::string command_line;
  std::string started_at;  // UTC, ISO 8601
  double wall_seconds = 0;
  std::size_t jobs_run = 0;
  bool interrupted = false;
  bool running = false;  // written at the start, so that a killed run leaves its manifest
  std::vector<ProcessInfo> processes;
};

// What manifest.json records of an experiment.
struct ManifestFacts {
  std::string program;
  const ExperimentPlan* plan = nullptr;
  std::string scenarios_folder;
  std::vector<PlannerSetting> planners;
  nlohmann::ordered_json environment;  // the generated fields' parameters (SPEC section 2)
  std::size_t jobs_planned = 0;
  std::size_t jobs_before = 0;  // already in results.jsonl when this session started
  Session session;
};

// manifest.json: the command line, program version, every parameter of every planner preset,
// the fields and seeds, the machine (hosts, cores, processes, threads) and the wall time, with the
// sessions of earlier runs on the folder (from `previous`, the manifest found there) before this one.
nlohmann::ordered_json experiment_manifest(const ManifestFacts& facts, const nlohmann::ordered_json& previous);

// The manifest in a folder, or null when there is none or it does not read.
nlohmann::ordered_json read_previous_manifest(const std::filesystem::path& file);

// The time now, UTC, as 2024-05-01T12:00:00Z.
std::string utc_now();

}  // namespace farlab::experiment
