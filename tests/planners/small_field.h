#pragma once

#include <memory>

#include "planners/planner.h"
#include "sim/generation.h"
#include "sim/trajectory.h"

namespace farlab::testing {

// The 5x5 field with 3 PoIs, 2 fires and 1 obstacle that issue 4's learners must solve:
//   B....
//   ...L.     B base, F fire, O obstacle, H/L PoIs at high / low risk
//   F....
//   O.H..
//   .FH..
// Best return 10.434 (both HR first, while the LR PoI still doubles them, then the LR, 15 steps).
inline std::shared_ptr<const Field> small_learning_field() {
  GenerationRequest r;
  r.width = r.height = 5;
  r.counts = {3, 2, 1};
  r.seed = 1;
  return std::make_shared<const Field>(generate_scenario(r));
}

// The metrics of a planner's greedy episode.
inline Metrics greedy_metrics(const Planner& planner) {
  return replay(planner.field(), greedy_actions(planner)).metrics;
}

}  // namespace farlab::testing
