#pragma once

#include <vector>

#include "planners/front/objective_point.h"

namespace farlab {

// The most PoIs a landing flight can reach that the exact front takes: its table holds
// 2^n * n states. Beyond, the front is refused, not guessed.
inline constexpr int kMaxFrontPois = 16;

// One point of the front and one flight that reaches it, from the base to the landing.
struct FrontPoint {
  ObjectivePoint point;  // as the replay of `actions` reports it
  std::vector<Action> actions;
};

// The exact front of a static field (SPEC section 12): the objective vectors (CR, EC, hr_first)
// of landing flights that no other landing flight dominates, one flight each, in order of CR
// descending, then EC descending.
struct ExactFront {
  std::vector<FrontPoint> points;
  // Whether some landing flight visits an HR PoI: else the front is over CR and EC alone.
  bool hr_objective = false;
};

// The PoIs (by index) a landing flight can visit: reachable, and worth the battery even alone.
std::vector<int> front_candidates(const Field& field);

// Throws std::invalid_argument naming the reason for a dynamic field or one with more than
// kMaxFrontPois candidates.
ExactFront exact_front(const Field& field);

}  // namespace farlab
