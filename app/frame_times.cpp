#include "app/frame_times.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace farlab::app {

void FrameTimes::log_to(const std::filesystem::path& path) {
  log_.open(path);
  if (!log_) throw std::runtime_error(fmt::format("{}: cannot write the frame-time log", path.string()));
  log_ << "seconds,frame_ms,training\n";
  log_start_ = Clock::now();
}

void FrameTimes::record(double seconds, Clock::time_point now, std::string_view state) {
  std::erase_if(recent_, [&](const auto& f) { return now - f.first > kWindow; });
  recent_.emplace_back(now, seconds);
  worst_ = 0;
  for (const auto& f : recent_) worst_ = std::max(worst_, f.second);
  if (log_.is_open()) {
    log_ << fmt::format("{:.4f},{:.3f},{}\n", std::chrono::duration<double>(now - log_start_).count(), seconds * 1000,
                        state);
  }
}

}  // namespace farlab::app
