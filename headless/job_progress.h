#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace farlab::headless {

// The progress of an experiment's jobs on stderr: jobs done of all, jobs per minute, time left.
// On a terminal one line redrawn in place (at most four times a second, and every second while
// long jobs run); elsewhere (a log file, a batch system's output) a plain line at each tenth of
// the jobs. Thread-safe.
class JobProgress {
 public:
  JobProgress();
  ~JobProgress();
  void update(std::size_t done, std::size_t total);
  // Prints a line of its own (a warning) without breaking the bar.
  void message(const std::string& line);
  // Ends the bar's line.
  void finish();

 private:
  void draw(bool force);  // with mutex_ held

  std::mutex mutex_;
  bool terminal_;
  bool drawn_ = false;
  std::size_t done_ = 0, total_ = 0;
  int tenths_printed_ = -1;
  std::chrono::steady_clock::time_point start_, last_;
  std::jthread ticker_;  // last: it draws with everything above
};

}  // namespace farlab::headless
