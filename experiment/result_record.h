#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "experiment/job.h"
#include "sim/dynamics.h"
#include "sim/fleet_metrics.h"
#include "sim/metrics.h"
#include "sim/metrics_spread.h"

namespace farlab::experiment {

inline constexpr std::string_view kResultFormat = "farlab-result/1";

// On a dynamic field: what became of the PoIs of one risk class, the class they had at the start.
struct StartRiskOutcome {
  int pois = 0;
  int rescued = 0;
  int lost = 0;
  friend bool operator==(const StartRiskOutcome&, const StartRiskOutcome&) = default;
};

// Flights on the unseen realisations of a field's fire (fire seeds s + 1 ... s + count): the mean
// and std of their metrics, and the PoIs each rescued, in seed order (to pair two sets of flights).
struct UnseenFlights : MetricsSpread {
  std::vector<int> rescued;
  int shield_overrides = 0;  // steps where the way-home shield overrode the policy, over all the flights
};

// SPEC section 11: the clairvoyant ceiling on the unseen realisations, the oracle's flight planned
// on each with the realisation (its default preset); exact when every one was proven the best that lands.
struct Ceiling {
  UnseenFlights flights;
  bool exact = false;
};

// SPEC section 12: the best return of a static field, the flight of the oracle's `return` preset;
// exact when proven.
struct BestReturn {
  double reward = 0;
  double energy = 0;  // its EC
  bool exact = false;
};

// SPEC section 12: where the greedy flight stands on its static field's exact front.
struct FrontPlace {
  bool on_front = false;  // a landing flight no landing flight dominates
  // Its hypervolume over the front's (reference point: CR 0, EC 0, hr_first the longest landing);
  // none when the front spans none.
  std::optional<double> hypervolume_ratio;
  friend bool operator==(const FrontPlace&, const FrontPlace&) = default;
};

// A fleet's flight (--fleet, SPEC section 10) beside its fleet metrics: its size, the UAVs that
// landed, and each UAV's part.
struct FleetOutcome {
  int size = 0;
  int landed = 0;
  std::vector<UavMetrics> uavs;  // size() of them

  // The PoIs its UAVs visited, each visited by one.
  int rescued() const;
  friend bool operator==(const FleetOutcome&, const FleetOutcome&) = default;
};

// The fleet outcome of a fleet's metrics.
FleetOutcome fleet_outcome(const FleetMetrics& metrics);

// One finished job, as a line of results.jsonl holds it.
struct ResultRecord {
  JobIdentity id;
  std::string program;   // "farlab-headless 0.1.0"
  std::string scenario;  // the field's name, e.g. "forest8-16-8-4-s3"
  TrainingBudget budget;
  Metrics metrics;  // of the greedy episode after training (SPEC section 3); a fleet's: FleetMetrics::fleet
  long episodes_trained = 0;
  double train_seconds = 0;
  std::string host;  // the machine that ran it, and its MPI rank (0 alone): for reading timings
  int rank = 0;
  // What the planner reports beside its metrics (Planner::summary), e.g. {"exact": true} for the oracle.
  nlohmann::json summary = nlohmann::json::object();
  // A dynamic field's fire (its seed the job's), each start class's PoIs, the greedy policy flown
  // closed-loop on realisations it never saw (none for the ceiling itself), and the ceiling there.
  std::optional<Dynamics> dynamics;
  std::array<StartRiskOutcome, kRiskCount> start_risk{};
  int shield_overrides = 0;  // steps of the greedy flight where the way-home shield overrode the policy
  std::optional<UnseenFlights> unseen;
  std::optional<Ceiling> ceiling;
  std::optional<BestReturn> best_return;  // on a static field
  // On a static field of at most kMaxFrontPois reachable PoIs: the flight against the exact front.
  std::optional<FrontPlace> front;
  // A fleet's job: the fleet beside its metrics (the fleet's best return and front are not computed).
  std::optional<FleetOutcome> fleet;
};

// The record as one line of results.jsonl: a JSON object on one line, then '\n'. Keys: format,
// program, preset and configuration (or scenario_file), scenario, seed, planner, planner_preset,
// budget, SPEC's metrics under their names (coverage, safety, energy, steps, collisions, returned,
// reward, reward_parts, rescue_step {HR, MR, LR}), episodes_trained, train_seconds, host, rank,
// and the planner's summary members (exact). On a dynamic field also lost, visited {HR, MR, LR}
// (the class at the visit), dynamics, start_risk {HR: {pois, rescued, lost}, ...}, fresh_fire (when
// true), shield (false, when flown without), shield_overrides, unseen {count, coverage, lost,
// safety, energy as {mean, std}, returned, rescued [per flight], shield_overrides} (when flown) and ceiling {the same
// members, exact} (when computed). On a static field best_return {reward, energy, exact} (when
// computed) and, with an exact front, front {on_front, hypervolume_ratio (when the front spans a volume)}.
// A fleet's job (SPEC section 10) has its fleet's metrics under the metrics' names (steps the
// makespan, returned when every UAV landed) and fleet {size, landed, uavs [{steps, collisions,
// visited, energy, returned, reward} per UAV]}.
std::string result_line(const ResultRecord& record);

// Reads a line's object back; throws FileError naming `source` and the field.
// The metrics read are those a report needs (coverage, safety, energy, steps, collisions,
// returned, reward); the summary holds every member this reader does not know.
ResultRecord record_from_json(const nlohmann::json& line, std::string_view source);

// The PoIs a flight rescued (visited).
int rescued_of(const Metrics& metrics);

// The unseen realisations a job flew, as a planner or as the ceiling; 0 when none.
int unseen_count(const ResultRecord& record);

// Whether the oracle (or another planner reporting it) proved its route the best; none if not said.
std::optional<bool> exact_of(const ResultRecord& record);

}  // namespace farlab::experiment
