#pragma once

#include <span>
#include <vector>

#include "python/flight_log.h"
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

// The whole observation of `state` into `obs` (observation_floats(field)), by sim's write_observation.
void write_planes(const Field& field, const EpisodeState& state, std::span<float> obs);
// The observation of `state` into `obs`, given `start`, the first observation of every episode on
// the field: until the fire first ticks, that is the start with the UAV moved, the visited PoIs
// gone and the battery plane, which writes far fewer cells than write_planes does.
void observe(const Field& field, const EpisodeState& state, std::span<const float> start, std::span<float> obs);
// `obs`, the observation of a state with the UAV on `from` at fire tick `tick`, updated to that
// of `after`, one step later by a step that did `result`: a few cells (the UAV, a visited PoI) and
// the battery plane, unless the fire ticked, which rewrites it in full.
void update_planes(const Field& field, int from, int tick, const EpisodeState& after, const StepResult& result,
                   std::span<float> obs);

// One episode (farlab.Env's) with its observation kept current in a caller's buffer.
class ObservedEpisode {
 public:
  explicit ObservedEpisode(const Field& field) : state_(start_episode(field)), log_(field) {}

  // Starts a new episode and writes its whole observation into `obs` (observation_floats(field)).
  void reset(const Field& field, std::span<float> obs);
  // Flies one step and updates `obs` to the state after it. Precondition: !state().done().
  StepResult step(const Field& field, Action action, std::span<float> obs);

  const EpisodeState& state() const { return state_; }
  const std::vector<Action>& actions() const { return log_.actions(); }
  Metrics metrics() const { return log_.metrics(state_); }

 private:
  EpisodeState state_;
  FlightLog log_;
};

}  // namespace farlab::python
