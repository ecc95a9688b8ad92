#include "headless/progress_bar.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace farlab::headless {

ProgressBar::ProgressBar(std::string unit)
    : unit_(std::move(unit)), enabled_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(long done, long total, const std::string& note) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && done < total && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  drawn_ = true;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double rate = seconds > 0 ? done / seconds : 0;
  const double fraction = total > 0 ? static_cast<double>(done) / total : 0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  const long left = rate > 0 ? static_cast<long>((total - done) / rate) : 0;
  fmt::print(stderr, "\r[{:=<{}}{: <{}}] {}/{} {}  {:.0f}/s  {}:{:02d} left  {}\x1b[K", "", filled, "", kWidth - filled,
             done, total, unit_, rate, left / 60, left % 60, note);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (drawn_) fmt::print(stderr, "\n");
  drawn_ = false;
}

}  // namespace farlab::headless
