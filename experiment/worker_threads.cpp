#include "experiment/worker_threads.h"

#include <fmt/format.h>

#include <exception>
#include <thread>
#include <vector>

namespace farlab::experiment {

std::string job_failure(const JobSpec& job, const std::string& reason) {
  return fmt::format("job {} failed: {}", job.id.key(), reason);
}

void run_worker_threads(JobQueue& queue, int threads, const JobRunner& run, std::stop_token stop) {
  const auto work = [&] {
    while (const auto index = queue.take()) {
      const JobSpec& job = queue.job(*index);
      try {
        if (const auto line = run(job, stop)) queue.finish(*line);
      } catch (const std::exception& e) {
        queue.fail(job_failure(job, e.what()));
      }
    }
  };
  std::vector<std::jthread> workers;
  for (int i = 0; i < threads; ++i) workers.emplace_back(work);
}

}  // namespace farlab::experiment
