#pragma once

#include <cstdint>

#include "sim/field.h"
#include "sim/random.h"

namespace farlab {

// The actions that can help in each cell of a known field (Eq. 9: the map is part of the
// state): a move that would leave the field or hit fire or an obstacle only costs energy
// (and safety), and L off the base only hovers. Learners that mask choose among the rest.
// Every cell keeps at least one action: L on the base, off the base the move back to where the
// UAV came from, and L in a free cell walled in so that it can never be reached.
class ActionMask {
 public:
  // `enabled` false allows every action everywhere (the unmasked learner).
  ActionMask(const Field& field, bool enabled);

  bool allows(int cell, Action a) const { return (bits_[cell] >> static_cast<int>(a)) & 1u; }
  // Bit a set where action a is allowed.
  std::uint8_t bits(int cell) const { return bits_[cell]; }
  int count(int cell) const;
  bool enabled() const { return enabled_; }

 private:
  std::vector<std::uint8_t> bits_;
  bool enabled_;
};

// The allowed action with the largest value (the first on ties): greedy Q or policy.
Action best_allowed(const float* values, std::uint8_t allowed);
Action best_allowed(const double* values, std::uint8_t allowed);

// One of the allowed actions of a cell, uniformly (one Rng draw).
Action random_allowed_action(const ActionMask& mask, int cell, Rng& rng);
// One of the actions whose bit `allowed` (non-zero) sets, uniformly (one Rng draw).
Action random_action_of(std::uint8_t allowed, Rng& rng);

// The allowed actions of a cell at fire tick `tick`: on a dynamic field an enabled mask also
// leaves out moves into cells burning then (SPEC section 7), keeping L (a hover) if none is left.
std::uint8_t allowed_at_tick(const ActionMask& mask, const Field& field, int cell, int tick);

}  // namespace farlab
