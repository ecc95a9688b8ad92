#pragma once

#include <csignal>
#include <initializer_list>
#include <vector>

namespace farlab::headless {

// Ctrl-C (and any other signal it is given, e.g. the SIGTERM a batch system or mpirun sends) as a
// request to stop long work that reports progress: while an InterruptFlag lives the first such
// signal raises it, for the work's progress callback or a watcher to turn into a stop request (a
// signal handler may not make one itself), and a second ends the program at once.
class InterruptFlag {
 public:
  explicit InterruptFlag(std::initializer_list<int> signals = {SIGINT}) : signals_(signals) {
    raised_ = 0;
    for (int s : signals_) std::signal(s, on_signal);
  }
  ~InterruptFlag() {
    for (int s : signals_) std::signal(s, SIG_DFL);
  }
  InterruptFlag(const InterruptFlag&) = delete;
  InterruptFlag& operator=(const InterruptFlag&) = delete;

  bool raised() const { return raised_ != 0; }

 private:
  static void on_signal(int signal) {
    raised_ = 1;
    std::signal(signal, SIG_DFL);
  }
  static inline volatile std::sig_atomic_t raised_ = 0;
  std::vector<int> signals_;
};

}  // namespace farlab::headless
