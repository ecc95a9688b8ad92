#pragma once

#include <span>

#include "sim/episode.h"

namespace farlab {

// What a network learner (DDQN, A2C) sees of a state: the observation planes of SPEC section 4
// (sim/observation.h), then what this planner adds, documented in docs/planners.md:
// - on a dynamic field, two scalars for the fire's future: the steps flown as a fraction of the
//   battery's steps (CE / E_base) and the phase of the next tick ((steps mod every) / every);
//   with the fire of the moment they make the state Markov on a fixed realisation;
// - with `distances`, one plane with 1 / (1 + d) on each waiting PoI, d its flight distance
//   from the UAV around the fire and obstacles of the moment (0 if unreachable), and two
//   scalars: 1 / (1 + d) of the nearest waiting PoI and the share of the battery left that the
//   flight home takes (capped at 1).
class NetworkInput {
 public:
  NetworkInput(const Field& field, bool distances);

  // Floats in one input.
  int size() const { return size_; }
  // Writes the input of `state` on `world` (the field or another realisation of its fire).
  void write(const Field& world, const EpisodeState& state, std::span<float> out) const;

 private:
  bool distances_;
  int size_;
};

// Flight distances (BFS steps) from the UAV's cell to every cell, around the fire and
// obstacles of the moment; -1 where unreachable. `out` is reused.
void distances_now(const Field& world, const EpisodeState& state, std::vector<int>& out);

}  // namespace farlab
