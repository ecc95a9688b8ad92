#pragma once

#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "experiment/job.h"

namespace farlab::experiment {

// The jobs still to run, handed out one at a time to whoever asks (this process's worker threads,
// and under MPI the other processes' through rank 0), and the one place finished lines go. Thread-safe.
class JobQueue {
 public:
  // Takes a finished job's line; called under the queue's lock, so one line at a time.
  using Sink = std::function<void(const std::string& line, std::size_t done, std::size_t total)>;

  JobQueue(std::vector<JobSpec> jobs, Sink sink, std::stop_token stop);

  // The next job to run; none once all are handed out, a stop is requested or a job failed.
  std::optional<std::size_t> take();
  const JobSpec& job(std::size_t index) const { return jobs_[index]; }
  std::size_t size() const { return jobs_.size(); }

  // Hands in a finished job's line. A sink that throws fails the queue.
  void finish(const std::string& line);
  // Stops handing out jobs; the first failure is the one reported.
  void fail(std::string why);

  std::size_t done() const;
  std::optional<std::string> failure() const;

 private:
  mutable std::mutex mutex_;
  std::vector<JobSpec> jobs_;
  Sink sink_;
  std::stop_token stop_;
  std::size_t next_ = 0;
  std::size_t done_ = 0;
  std::optional<std::string> failure_;
};

}  // namespace farlab::experiment
