#pragma once

#include <span>
#include <vector>

#include "planners/flight_paths.h"
#include "planners/reward_weights.h"
#include "sim/random.h"

namespace farlab {

// A flight of a static field flown from the start with step().
struct FlownFlight {
  std::vector<Action> actions;  // those taken: the flight ends where the episode does
  std::vector<int> poi_order;   // the PoIs it visits, in order
  double reward = 0;            // its total reward (Eq. 10), under the weights it was flown with
  bool landed = false;
};

// Flies `actions` on `field` until they or the episode end, its reward summed under `weights`.
FlownFlight fly_flight(const Field& field, std::span<const Action> actions, const RewardWeights& weights = {});

// How far polish_flight searches.
struct PolishBudget {
  int flights = 20000;  // candidate flights flown, at most
  int restarts = 0;     // perturbations of the best order (route_perturbation.h), each searched again
};

// The learner's route-level improvement step on a static field: the order in which `flight`
// visits its PoIs, improved by iterated local search (insertion of PoIs it leaves out, drop and
// drop-and-insert, 2-opt, Or-opt of segments of 1-3 either way round, then restarts from
// perturbations of the best), each candidate order flown leg by leg (route_actions) with step()
// and taken only if it lands with a higher total reward under `weights`. Never returns a flight
// of lower reward than `flight`'s.
FlownFlight polish_flight(const Field& field, const FlightPaths& paths, std::span<const Action> flight,
                          const PolishBudget& budget, Rng& rng, const RewardWeights& weights = {});

}  // namespace farlab
