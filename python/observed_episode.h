#pragma once

#include <span>
#include <vector>

#include "sim/episode.h"
#include "sim/metrics.h"
#include "sim/observation.h"

namespace farlab::python {

// The planes a Python learner sees: SPEC section 4's planes (sim/observation.h), then the battery
// fraction as one more plane holding that value in every cell, so that an observation is a single
// float32 array (planes, height, width) as convolutional and flattening policies expect.
inline constexpr int kPlanes = kObservationPlanes + 1;
inline constexpr int kBatteryPlane = kObservationPlanes;

// Floats in one observation: kPlanes * width * height.
inline int observation_floats(const Field& field) { return kPlanes * field.cell_count(); }

// One episode, its actions so far (for its trajectory and its picture), with its observation kept
// current in a caller's buffer: a step changes a few cells of it (the UAV, a visited PoI) and the
// battery plane; only a reset and, on a dynamic field, a fire tick rewrite it in full (by sim's
// write_observation).
class ObservedEpisode {
 public:
  explicit ObservedEpisode(const Field& field) : state_(start_episode(field)), tracker_(field) {}

  // Starts a new episode and writes its whole observation into `obs` (observation_floats(field)).
  void reset(const Field& field, std::span<float> obs);
  // Starts a new episode whose observation the caller writes: every episode of a field starts
  // with the same one, which a caller keeps and copies.
  void restart(const Field& field);
  // Flies one step and updates `obs` to the state after it. Precondition: !state().done().
  StepResult step(const Field& field, Action action, std::span<float> obs);
  // Flies one step; the caller writes its observation with observe(). Precondition: !state().done().
  StepResult step(const Field& field, Action action);
  // Writes the observation of the state into `obs`, given `start`, the first observation of every
  // episode on the field: until the fire first ticks, that is the start with the UAV moved, the
  // visited PoIs gone and the battery plane, writes far fewer cells than write_observation does.
  void observe(const Field& field, std::span<const float> start, std::span<float> obs) const;

  const EpisodeState& state() const { return state_; }
  const std::vector<Action>& actions() const { return actions_; }
  Metrics metrics() const { return tracker_.metrics(state_); }

 private:
  EpisodeState state_;
  MetricsTracker tracker_;
  std::vector<Action> actions_;
};

}  // namespace farlab::python
