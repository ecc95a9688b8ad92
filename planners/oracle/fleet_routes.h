#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "planners/oracle/fleet_assignment.h"
#include "planners/oracle/route_problem.h"
#include "sim/present.h"

namespace farlab {

// The PoIs of `pois` in order of their bearing from the base (exactly, on integers), the
// nearer first on one bearing: the sweep that assign_pois cuts into runs.
std::vector<int> sweep_order(const FieldDefinition& field, const Present& present, std::vector<int> pois);

// The routes of a fleet of `k` on a static field (the fire of its start), all from the base.
struct StaticFleetRoutes {
  std::vector<UavRoute> routes;  // k of them
  // If the split is exact: the value no fleet flight beats, the best split flown on shortest
  // legs with no UAV in another's way.
  std::optional<FleetValue> bound;
};

// Exactly up to `exact_limit` candidates: each set's fewest steps (SubsetRoutes), then the best
// partition (best_partition). Beyond: assign_pois, each UAV's route by exact_route on up to 12
// PoIs and heuristic_route (`restarts`, seeded by `seed`) beyond, on legs that cross no PoI where
// there is such a leg.
StaticFleetRoutes static_fleet_routes(const RouteProblem& problem, int k, int exact_limit, int restarts,
                                      std::uint64_t seed);

}  // namespace farlab
