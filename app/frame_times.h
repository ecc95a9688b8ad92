#pragma once

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <utility>
#include <vector>

namespace farlab::app {

// How long the window's frames take: the longest of the last two seconds for the status line
// (training must never make the window stutter), and, if asked, every frame in a log file.
class FrameTimes {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::seconds kWindow{2};

  // Logs every frame from now on to `path` as CSV lines "seconds,frame_ms,training state",
  // seconds since the log was opened. Throws std::runtime_error naming the path if it cannot be written.
  void log_to(const std::filesystem::path& path);
  // A frame that took `seconds` to build, draw and present ended at `now`, while training was in `state`.
  void record(double seconds, Clock::time_point now, std::string_view state);
  // The longest frame of the kWindow before the last one recorded; 0 before any.
  double worst_recent() const { return worst_; }

 private:
  std::vector<std::pair<Clock::time_point, double>> recent_;
  double worst_ = 0;
  std::ofstream log_;
  Clock::time_point log_start_{};
};

}  // namespace farlab::app
