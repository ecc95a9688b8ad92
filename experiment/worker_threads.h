#pragma once

#include <functional>
#include <optional>
#include <stop_token>
#include <string>

#include "experiment/job_queue.h"

namespace farlab::experiment {

// Runs a job and gives its line for results.jsonl; none when `stop` cut it short. May throw.
using JobRunner = std::function<std::optional<std::string>(const JobSpec& job, std::stop_token stop)>;

// `threads` worker threads take jobs from the queue, run them and hand in their lines until the
// queue runs dry; returns when all are done. A job that throws fails the queue with the job's
// key and the reason, and the other workers stop taking jobs.
void run_worker_threads(JobQueue& queue, int threads, const JobRunner& run, std::stop_token stop);

// What a failed job reports: "forest8 16-8-4 seed 3 qlearning (tuned): REASON".
std::string job_failure(const JobSpec& job, const std::string& reason);

}  // namespace farlab::experiment
