#include "experiment/job_queue.h"

#include <exception>

namespace farlab::experiment {

JobQueue::JobQueue(std::vector<JobSpec> jobs, Sink sink, std::stop_token stop)
    : jobs_(std::move(jobs)), sink_(std::move(sink)), stop_(std::move(stop)) {}

std::optional<std::size_t> JobQueue::take() {
  const std::lock_guard lock(mutex_);
  if (failure_ || stop_.stop_requested() || next_ >= jobs_.size()) return std::nullopt;
  return next_++;
}

void JobQueue::finish(const std::string& line) {
  const std::lock_guard lock(mutex_);
  if (failure_) return;  // the sink failed before: nothing more goes to it
  try {
    sink_(line, done_ + 1, jobs_.size());
    ++done_;
  } catch (const std::exception& e) {
    failure_ = e.what();
  }
}

void JobQueue::fail(std::string why) {
  const std::lock_guard lock(mutex_);
  if (!failure_) failure_ = std::move(why);
}

std::size_t JobQueue::done() const {
  const std::lock_guard lock(mutex_);
  return done_;
}

std::optional<std::string> JobQueue::failure() const {
  const std::lock_guard lock(mutex_);
  return failure_;
}

}  // namespace farlab::experiment
