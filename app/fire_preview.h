#pragma once

#include <memory>

#include "sim/episode.h"
#include "sim/field.h"

namespace farlab::app {

// The fire of a dynamic field scrubbed through time without a flight: the world after a number
// of fire ticks with the UAV held on the base and no PoI visited, as the Dynamics panel's
// preview draws it. Scrubbing forward advances from the tick shown; back starts again.
class FirePreview {
 public:
  // Shows `field` (null or static: nothing) at tick 0; a field already shown keeps its tick.
  void show(std::shared_ptr<const Field> field);
  // Moves to `tick`, clamped to 0..last_tick().
  void seek(int tick);

  bool empty() const { return field_ == nullptr; }
  int tick() const { return state_.tick; }
  // The step after which the tick shown falls (SPEC section 7: tick k follows step k * every).
  int step() const { return field_ ? state_.tick * field_->tick_every() : 0; }
  // The last tick at which the world still changes: the fire's last ignition, and with flee as
  // many ticks more as the PoIs may need to run (the field's width plus height), within the
  // ticks an episode can reach.
  int last_tick() const { return last_tick_; }
  // The world at tick(). Precondition: !empty().
  const EpisodeState& state() const { return state_; }

 private:
  std::shared_ptr<const Field> field_;
  EpisodeState state_;
  int last_tick_ = 0;
};

}  // namespace farlab::app
