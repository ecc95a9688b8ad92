#pragma once

#include <vector>

#include "sim/episode.h"
#include "sim/metrics.h"

namespace farlab::python {

// What Python tells of an episode beside its state: its actions so far (for its trajectory and its
// picture) and its metrics.
class FlightLog {
 public:
  explicit FlightLog(const Field& field) : tracker_(field) {}

  // A new episode starts.
  void restart(const Field& field) {
    tracker_ = MetricsTracker(field);
    actions_.clear();
  }
  // The step by `action` that did `result` and left the episode in `after`.
  void record(Action action, const EpisodeState& after, const StepResult& result) {
    tracker_.record(after, result);
    actions_.push_back(action);
  }

  const std::vector<Action>& actions() const { return actions_; }
  // The metrics of the episode, now in `state`.
  Metrics metrics(const EpisodeState& state) const { return tracker_.metrics(state); }

 private:
  MetricsTracker tracker_;
  std::vector<Action> actions_;
};

}  // namespace farlab::python
