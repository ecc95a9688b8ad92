#pragma once

#include <vector>

#include "planners/generalist/candidate_features.h"

namespace farlab {

// A PoI order flown from a present on the fire of the moment, as the environment resolves each
// step (SPEC section 2) with that fire frozen: exact on a static field, the plan of a crew
// without a forecast on a spreading one.
struct OrderFlight {
  std::vector<Action> actions;
  EpisodeState end;  // the state after the last action

  // Better by the oracle's order (planners/oracle/oracle_objective.h): landing, then more PoIs
  // visited, then more energy left.
  bool better_than(const OrderFlight& other) const;
};

// Leg by leg a shortest flight to each PoI of `order` not visited yet (entering no other waiting
// PoI where a shortest flight can), then home and L on the base; it ends where the episode would.
OrderFlight fly_order(const PresentPaths& paths, const std::vector<int>& order);

}  // namespace farlab
