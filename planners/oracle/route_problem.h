#pragma once

#include <cstdint>
#include <vector>

#include "sim/field.h"

namespace farlab {

// The oracle's view of a field: the base and the PoIs worth routing to, with shortest
// fire- and obstacle-free flight distances between them (BFS on the grid).
struct RouteProblem {
  explicit RouteProblem(const Field& field);

  // Node 0 is the base; node k >= 1 is PoI candidates[k - 1].
  std::vector<int> candidates;             // PoIs reachable and worth the battery even alone
  std::vector<std::vector<int>> distance;  // between nodes, in flight steps
  int node_count() const { return static_cast<int>(candidates.size()) + 1; }

  // Whether a flight of `length` steps that visits `visits` PoIs still lands (route_lands).
  bool lands(int length, int visits) const;

  // Flight steps from the base through `order` (PoI nodes) and back, without the landing.
  int length(const std::vector<int>& order) const;

  Risk risk(int node) const { return field->pois()[candidates[node - 1]].risk; }

  const Field* field;
};

// A Held-Karp table's steps for a (visited set, last PoI) that no route reaches.
inline constexpr std::uint16_t kUnreachedSteps = 0xffff;

// A route: PoI nodes in visiting order and its flight steps back to the base (no landing).
struct Route {
  std::vector<int> order;
  int length = 0;
  // Better: more PoIs, then fewer steps.
  bool better_than(const Route& other) const {
    if (order.size() != other.order.size()) return order.size() > other.order.size();
    return length < other.length;
  }
};

// Whether `order` puts every HR before any MR and every MR before any LR, among the PoIs
// the route could ever take: a PoI of a lower class only once all candidates of the higher
// classes are in the route.
bool respects_priority(const RouteProblem& problem, const std::vector<int>& order);

}  // namespace farlab
