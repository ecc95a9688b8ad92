#include "headless/job_progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace farlab::headless {

namespace {

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{}:{:02d}", s / 60, s % 60);
}

}  // namespace

JobProgress::JobProgress() : terminal_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {
  if (!terminal_) return;
  // The clock and the time left keep moving while jobs of a minute run.
  ticker_ = std::jthread([this](std::stop_token stop) {
    while (!stop.stop_requested()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      const std::lock_guard lock(mutex_);
      if (drawn_ && std::chrono::steady_clock::now() - last_ >= std::chrono::seconds(1)) draw(true);
    }
  });
}

JobProgress::~JobProgress() {
  if (ticker_.joinable()) {
    ticker_.request_stop();
    ticker_.join();
  }
  finish();
}

void JobProgress::update(std::size_t done, std::size_t total) {
  const std::lock_guard lock(mutex_);
  done_ = done;
  total_ = total;
  draw(done == total);
}

void JobProgress::draw(bool force) {
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - start_).count();
  // Jobs per minute over this session; the time left assumes the rest go at the same pace.
  const double per_minute = seconds > 0 && done_ > 0 ? 60.0 * static_cast<double>(done_) / seconds : 0;
  const std::string left =
      per_minute > 0 ? clock_text(60.0 * static_cast<double>(total_ - done_) / per_minute) + " left" : "time left: -";
  const std::string text =
      fmt::format("{}/{} jobs  {:.1f} jobs/min  {} elapsed  {}", done_, total_, per_minute, clock_text(seconds), left);
  if (!terminal_) {
    const int tenths = total_ > 0 ? static_cast<int>(10 * done_ / total_) : 10;
    if (tenths == tenths_printed_) return;
    tenths_printed_ = tenths;
    fmt::print(stderr, "experiment: {}\n", text);
    std::fflush(stderr);
    return;
  }
  if (!force && drawn_ && now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  drawn_ = true;
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? static_cast<int>(kWidth * done_ / total_) : kWidth;
  fmt::print(stderr, "\r[{:=<{}}{: <{}}] {}\x1b[K", "", filled, "", kWidth - filled, text);
  std::fflush(stderr);
}

void JobProgress::message(const std::string& line) {
  const std::lock_guard lock(mutex_);
  if (terminal_ && drawn_) fmt::print(stderr, "\r\x1b[K");
  fmt::print(stderr, "{}\n", line);
  if (terminal_ && drawn_) draw(true);
  std::fflush(stderr);
}

void JobProgress::finish() {
  const std::lock_guard lock(mutex_);
  if (terminal_ && drawn_) fmt::print(stderr, "\n");
  drawn_ = false;
}

}  // namespace farlab::headless
