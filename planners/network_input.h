#pragma once

#include <span>

#include "sim/present.h"

namespace farlab {

// What a network learner (DDQN, A2C) sees of a state: the observation planes of SPEC section 4
// (sim/observation.h; without `planes`, only its battery fraction), then what this planner adds,
// documented in docs/ddqn_a2c_ga.md:
// - on a dynamic field, two scalars for the fire's future: the steps flown as a fraction of the
//   battery's steps (CE / E_base) and the phase of the next tick ((steps mod every) / every);
//   with the fire of the moment they make the state Markov on a fixed realisation;
// - with `distances`, one plane with 1 / (1 + d) on each waiting PoI, d its flight distance
//   from the UAV around the fire and obstacles of the moment (0 if unreachable), and two
//   scalars: 1 / (1 + d) of the nearest waiting PoI and the share of the battery left that the
//   flight home takes (capped at 1);
// - with `action_features`, for each of the five actions what it does (d_P and d_B: flight
//   distances to the nearest waiting PoI and to the base around the fire and obstacles of the
//   moment): for a move into a free cell t, the class of the waiting PoI it holds (1 HR, 0.5 MR,
//   0.25 LR, 0 none), how much
//   closer t is to the nearest waiting PoI and to the base (d(here) - d(t): 1, 0 or -1; 0 where
//   unreachable), and 1 / (1 + m) with m the steps the battery has to spare after the move and
//   the flight t -> base (-1 when it could not get home); a blocked move: 0, 0, 0, -1; L: 0, 0, 0
//   and 1 on the base, -1 elsewhere. Then the shares of the PoIs visited and of LR PoIs
//   waiting (N_LR of Eq. 13, over all PoIs), 1 / (1 + d_P) and 1 / (1 + d_B) of the UAV's cell
//   (0 when unreachable).
// - without `planes`, the observation's seven planes are left out (the battery fraction stays):
//   with the action features, a small input that does not grow with the field.
struct NetworkInputParts {
  bool planes = true;
  bool distances = false;
  bool action_features = false;
};

class NetworkInput {
 public:
  NetworkInput(const FieldDefinition& field, NetworkInputParts parts);

  // Floats in one input.
  int size() const { return size_; }
  // Writes the input of the present.
  void write(const Present& now, std::span<float> out) const;

 private:
  // The distance plane and scalars of `state` from out[at]; returns the index after them.
  int write_distances(const Present& now, std::span<float> out, int at) const;
  // The action features of `state`, 4 * kActionCount + 4 floats.
  void write_action_features(const Present& now, std::span<float> out) const;

  NetworkInputParts parts_;
  int size_;
};

// Flight distances (BFS steps) from the UAV's cell to every cell, around the fire and
// obstacles of the moment; -1 where unreachable. `out` is reused.
void distances_now(const Present& now, std::vector<int>& out);
// The cells closed at the moment of `state`: obstacles and the fire of its tick, but not the UAV's
// own cell (a cell igniting under the UAV does not hold it, SPEC section 7). `out` is reused.
void closed_now(const Present& now, std::vector<std::uint8_t>& out);

}  // namespace farlab
