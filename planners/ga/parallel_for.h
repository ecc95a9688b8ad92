#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <stop_token>
#include <thread>
#include <vector>

namespace farlab {

// A fixed set of worker threads that run fn(i) for every i of a range and return when all are
// done. Which thread runs which i varies; callers write results by index, so results do not
// depend on the thread count.
class ParallelFor {
 public:
  // `threads` in all, the calling thread included; 0: std::thread::hardware_concurrency().
  explicit ParallelFor(int threads);
  ~ParallelFor();
  ParallelFor(const ParallelFor&) = delete;
  ParallelFor& operator=(const ParallelFor&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls fn(i) for i in [0, n) on the workers and the caller. fn must not throw.
  void run(int n, const std::function<void(int)>& fn);

 private:
  void work(std::stop_token stop);
  void drain();

  std::mutex mutex_;
  std::condition_variable_any wake_;
  std::condition_variable done_;
  std::uint64_t round_ = 0;  // bumped for every run(); workers wait for a new one
  int busy_ = 0;             // workers still draining the current round
  const std::function<void(int)>* fn_ = nullptr;
  int n_ = 0;
  std::atomic<int> next_{0};
  std::vector<std::jthread> workers_;  // last: they start after everything above exists
};

}  // namespace farlab
