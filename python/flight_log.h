#pragma once

#include <cstdint>
#include <vector>

#include "sim/episode.h"
#include "sim/fleet_metrics.h"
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

// FlightLog's counterpart for a fleet (SPEC section 10): its joint actions, which UAVs flew each,
// and its metrics.
class FleetLog {
 public:
  explicit FleetLog(const Field& field) : tracker_(field) {}

  void restart(const Field& field) {
    tracker_ = FleetMetricsTracker(field);
    actions_.clear();
    flew_.clear();
  }
  void record(const JointAction& actions, const FleetState& after, const FleetStepResult& result) {
    tracker_.record(after, result);
    actions_.push_back(actions);
    flew_.push_back(result.flew);
  }

  const std::vector<JointAction>& actions() const { return actions_; }
  // Bit u of step k: UAV u flew it.
  const std::vector<std::uint8_t>& flew() const { return flew_; }
  FleetMetrics metrics(const FleetState& state) const { return tracker_.metrics(state); }

 private:
  FleetMetricsTracker tracker_;
  std::vector<JointAction> actions_;
  std::vector<std::uint8_t> flew_;
};

}  // namespace farlab::python
