#pragma once

#include <optional>
#include <stop_token>
#include <string_view>

#include "experiment/best_return.h"
#include "experiment/ceiling.h"
#include "experiment/front_cache.h"
#include "experiment/job.h"
#include "experiment/result_record.h"
#include "planners/registry.h"

namespace farlab::experiment {

// The values a job's planner runs with: its preset's, on this thread alone (a planner's own
// `threads` parameter, if it has one, is 1: the experiment's parallelism is one job per worker).
// Throws std::invalid_argument for an unknown planner or preset.
PlannerValues job_values(const PlannerRegistry& registry, std::string_view planner, std::string_view preset);
// The values of the job's planner: job_values() training on the field's own fire or on fresh
// ones as the job says.
PlannerValues job_values(const PlannerRegistry& registry, const JobIdentity& job);

// What a job compares itself with, beside its own flight: each computed once per field.
struct FieldReferences {
  CeilingCache ceilings;         // on a dynamic field's unseen fires
  BestReturnCache best_returns;  // on a static field
  FrontCache fronts;             // on a static field with at most kMaxFrontPois reachable PoIs
};

// Runs one job: builds its field, makes its planner with job_values() seeded with the job's seed,
// trains it within the budget, and flies one greedy episode. On a dynamic field with job.unseen,
// it also flies the policy on that many other realisations of the fire (greedy_episode(planner,
// world)) and takes the clairvoyant ceiling on them from `references`; the ceiling's own job (the
// oracle's default preset) takes the ceiling alone, its flight on a realisation being the ceiling.
// On a static field it takes the field's best return from `references`, and places the flight on
// the field's exact front, where there is one. A fleet's job (job.id.fleet) flies the planner's
// greedy fleet episode (greedy_fleet_episode), and its unseen flights and ceiling are fleets' too;
// it has no best return or front. The same job gives the same record on every run,
// but for train_seconds. Nothing when `stop` was requested: a planner cut short is not the job's
// result.
std::optional<ResultRecord> run_job(const JobSpec& job, const PlannerRegistry& registry, std::string_view program,
                                    FieldReferences& references, std::stop_token stop);

}  // namespace farlab::experiment
