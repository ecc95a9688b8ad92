#pragma once

#include <chrono>
#include <string>

namespace farlab::headless {

// A one-line progress bar on stderr, redrawn at most ten times a second, and only when
// stderr is a terminal (logs and pipes stay clean).
class ProgressBar {
 public:
  explicit ProgressBar(std::string unit);
  ~ProgressBar();
  // Shows `done` of `total`, with `note` after the rate (e.g. the latest reward).
  void update(long done, long total, const std::string& note = {});
  // Ends the line.
  void finish();

 private:
  std::string unit_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace farlab::headless
