#include "planners/oracle/fleet_routes.h"

#include <algorithm>

#include "planners/oracle/exact_route.h"
#include "planners/oracle/heuristic_route.h"
#include "planners/oracle/subset_routes.h"
#include "sim/random.h"

namespace farlab {

std::vector<int> sweep_order(const FieldDefinition& f, const Present& present, std::vector<int> pois) {
  const Cell base = f.cell(f.base_index());
  const auto offset = [&](int poi) {
    const Cell c = f.cell(present.poi_cell(poi));
    return std::pair<long, long>{c.x - base.x, c.y - base.y};
  };
  // Bearings from east through south (y grows downward), a full turn; the upper half first.
  const auto half = [](std::pair<long, long> v) { return v.second < 0 || (v.second == 0 && v.first < 0); };
  std::stable_sort(pois.begin(), pois.end(), [&](int a, int b) {
    const auto va = offset(a), vb = offset(b);
    if (half(va) != half(vb)) return !half(va);
    const long cross = va.first * vb.second - va.second * vb.first;
    if (cross != 0) return cross > 0;
    return va.first * va.first + va.second * va.second < vb.first * vb.first + vb.second * vb.second;
  });
  return pois;
}

namespace {

constexpr int kMostExactRoutePois = 12;  // exact_route on one UAV's PoIs in the search: 2^12 * 12 entries

// Steps between the nodes of a problem by paths that cross no PoI, where there is one (else the
// distance): the legs a UAV flies that must not take another's PoI.
std::vector<std::vector<int>> clear_distances(const RouteProblem& problem) {
  const Field& f = *problem.field;
  std::vector<int> cells = {f.base_index()};
  for (int k : problem.candidates) cells.push_back(f.index(f.pois()[k].cell));
  std::vector<std::uint8_t> poi(f.cell_count(), 0);
  for (const Poi& p : f.pois()) poi[f.index(p.cell)] = 1;
  std::vector<std::vector<int>> out = problem.distance;
  std::vector<int> d, layer, next;
  for (std::size_t a = 0; a < cells.size(); ++a) {
    // Breadth first from node a, a PoI cell reached but never flown through.
    d.assign(f.cell_count(), -1);
    d[cells[a]] = 0;
    layer = {cells[a]};
    while (!layer.empty()) {
      next.clear();
      for (int at : layer) {
        if (at != cells[a] && poi[at]) continue;
        for (Action m : {Action::North, Action::East, Action::South, Action::West}) {
          const int to = f.target(at, m);
          if (to < 0 || f.closed()[to] || d[to] >= 0) continue;
          d[to] = d[at] + 1;
          next.push_back(to);
        }
      }
      layer.swap(next);
    }
    for (std::size_t b = 0; b < cells.size(); ++b)
      if (d[cells[b]] >= 0) out[a][b] = d[cells[b]];
  }
  return out;
}

StaticFleetRoutes exact_split(const RouteProblem& problem, int k) {
  const SubsetRoutes sets(problem);
  const std::uint32_t masks = std::uint32_t{1} << problem.candidates.size();
  std::vector<int> cost(masks);
  for (std::uint32_t m = 0; m < masks; ++m) cost[m] = sets.length(m) == SubsetRoutes::kNoRoute ? kNoFlight : sets.length(m) + 1;
  const FleetPartition best = best_partition(cost, k);
  StaticFleetRoutes out;
  for (std::uint32_t m : best.masks) out.routes.push_back({sets.order(m), cost[m]});
  out.bound = FleetValue{true, best.visited, best.makespan, best.uav_steps};
  return out;
}

}  // namespace

StaticFleetRoutes static_fleet_routes(const RouteProblem& problem, int k, int exact_limit, int restarts,
                                      std::uint64_t seed) {
  const int n = static_cast<int>(problem.candidates.size());
  if (n <= std::min(exact_limit, kMaxSubsetPois)) return exact_split(problem, k);
  const std::vector<std::vector<int>> clear = clear_distances(problem);
  std::vector<int> node_of(problem.field->poi_count(), -1);
  for (int i = 0; i < n; ++i) node_of[problem.candidates[i]] = i + 1;
  const UavRouter route = [&](int, const std::vector<int>& pois) {
    RouteProblem sub = problem;
    sub.candidates = pois;
    std::vector<int> nodes = {0};
    for (int poi : pois) nodes.push_back(node_of[poi]);
    sub.distance.assign(nodes.size(), std::vector<int>(nodes.size()));
    for (std::size_t a = 0; a < nodes.size(); ++a)
      for (std::size_t b = 0; b < nodes.size(); ++b) sub.distance[a][b] = clear[nodes[a]][nodes[b]];
    Rng rng(seed);
    const Route r = static_cast<int>(pois.size()) <= kMostExactRoutePois ? exact_route(sub, false)
                                                                          : heuristic_route(sub, false, restarts, rng);
    UavRoute out{{}, r.length + 1};
    for (int node : r.order) out.order.push_back(pois[node - 1]);
    return out;
  };
  const EpisodeState start = start_episode(*problem.field);
  StaticFleetRoutes out;
  out.routes = assign_pois(k, sweep_order(*problem.field, Present(*problem.field, start), problem.candidates), route);
  return out;
}

}  // namespace farlab
