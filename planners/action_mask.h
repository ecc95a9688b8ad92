#pragma once

#include <cstdint>

#include "sim/present.h"
#include "sim/random.h"

namespace farlab {

// The actions that can help in each cell of a known field (Eq. 9: the map is part of the
// state): a move that would leave the field or hit fire or an obstacle only costs energy
// (and safety), and L off the base only hovers. Learners that mask choose among the rest.
// Every cell keeps at least one action: L on the base, off the base the move back to where the
// UAV came from, and L in a free cell walled in so that it can never be reached.
// With `home_when_done`, once no PoI is waiting (each visited or lost) only the moves a step
// closer to the base, and L on it, are left: after the last rescue no other action can add to the
// reward (Eq. 10: no visit is left to pay, every step costs r_pow).
class ActionMask {
 public:
  // `enabled` false allows every action everywhere (the unmasked learner).
  ActionMask(const FieldDefinition& field, bool enabled, bool home_when_done = false);

  bool allows(int cell, Action a) const { return (bits_[cell] >> static_cast<int>(a)) & 1u; }
  // Bit a set where action a is allowed.
  std::uint8_t bits(int cell) const { return bits_[cell]; }
  // The allowed actions in the present: on a dynamic field, enabled, also no move into a cell
  // burning now; L when nothing is left (the UAV walled in by fire hovers); with home_when_done
  // and no PoI waiting, only the way home among them (all of them where the fire blocks it).
  std::uint8_t bits(const Present& present) const;
  // The same without home_when_done for the UAV moved to `cell`.
  std::uint8_t bits(const Present& present, int cell) const;
  int count(int cell) const;

 private:
  bool enabled_;
  bool home_when_done_;
  std::vector<std::uint8_t> bits_;
  std::vector<std::uint8_t> homeward_;  // per cell: the moves a step closer to the base, L on it
};

// The allowed action with the largest value (the first on ties): greedy Q or policy.
// Inline: it runs on every step of tabular Q-learning.
template <typename Real>
Action best_allowed(const Real* values, std::uint8_t allowed) {
  int best = -1;
  for (int a = 0; a < kActionCount; ++a)
    if (((allowed >> a) & 1u) && (best < 0 || values[a] > values[best])) best = a;
  return static_cast<Action>(best);
}

// One of the allowed actions of a cell, uniformly (one Rng draw).
Action random_allowed_action(const ActionMask& mask, int cell, Rng& rng);
// One of the actions whose bits are set, uniformly (one Rng draw). Precondition: allowed != 0.
Action random_allowed_action(std::uint8_t allowed, Rng& rng);

}  // namespace farlab
