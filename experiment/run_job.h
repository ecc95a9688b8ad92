#pragma once

#include <optional>
#include <stop_token>
#include <string_view>

#include "experiment/job.h"
#include "experiment/result_record.h"
#include "planners/registry.h"

namespace farlab::experiment {

// Runs one job: builds its field, makes its planner seeded with the job's seed, trains it within
// the budget on this thread alone (a planner's own `threads` parameter, if it has one, is set to
// 1: the experiment's parallelism is one job per worker), and flies one greedy episode. The same
// job gives the same record on every run, but for train_seconds. Nothing when `stop` was requested:
// a planner cut short is not the job's result.
std::optional<ResultRecord> run_job(const JobSpec& job, const PlannerRegistry& registry, std::string_view program,
                                    std::stop_token stop);

}  // namespace farlab::experiment
