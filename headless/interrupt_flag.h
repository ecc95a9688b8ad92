#pragma once

#include <csignal>

namespace farlab::headless {

// Ctrl-C as a request to stop long work that reports progress: while an InterruptFlag lives the
// first SIGINT raises it, for the work's progress callback to turn into a stop request (a signal
// handler may not make one itself), and a second ends the program at once.
class InterruptFlag {
 public:
  InterruptFlag() {
    raised_ = 0;
    std::signal(SIGINT, on_interrupt);
  }
  ~InterruptFlag() { std::signal(SIGINT, SIG_DFL); }
  InterruptFlag(const InterruptFlag&) = delete;
  InterruptFlag& operator=(const InterruptFlag&) = delete;

  bool raised() const { return raised_ != 0; }

 private:
  static void on_interrupt(int) {
    raised_ = 1;
    std::signal(SIGINT, SIG_DFL);
  }
  static inline volatile std::sig_atomic_t raised_ = 0;
};

}  // namespace farlab::headless
