#include "planners/oracle/fleet_assignment.h"

#include <algorithm>
#include <map>
#include <utility>

namespace farlab {

FleetValue planned_value(const std::vector<UavRoute>& routes) {
  FleetValue v{true, 0, 0, 0};
  for (const UavRoute& r : routes) {
    if (r.steps == kNoFlight) {
      v.landed = false;
      continue;
    }
    v.visited += static_cast<int>(r.order.size());
    v.makespan = std::max(v.makespan, r.steps);
    v.uav_steps += r.steps;
  }
  return v;
}

namespace {

// PoIs held by each UAV and their routes, improved by moves and swaps; routes are remembered by
// (UAV, PoIs), as the search asks for the same ones again and again.
class AssignmentSearch {
 public:
  AssignmentSearch(int uavs, const UavRouter& route) : uavs_(uavs), route_(route) {}

  struct Split {
    std::vector<std::vector<int>> pois;
    std::vector<UavRoute> routes;
    FleetValue value;
  };

  Split split(std::vector<std::vector<int>> pois) {
    Split s{std::move(pois), std::vector<UavRoute>(uavs_), {}};
    for (int u = 0; u < uavs_; ++u) s.routes[u] = routed(u, s.pois[u]);
    s.value = planned_value(s.routes);
    return s;
  }

  // First improvement, moves before swaps, until neither helps.
  void improve(Split& s) {
    for (bool improved = true; improved;) {
      improved = false;
      const auto take = [&](int a, std::vector<int> pa, int b, std::vector<int> pb) {
        std::vector<UavRoute> routes = s.routes;
        routes[a] = routed(a, pa);
        routes[b] = routed(b, pb);
        const FleetValue v = planned_value(routes);
        if (!v.better_than(s.value)) return false;
        s.pois[a] = std::move(pa);
        s.pois[b] = std::move(pb);
        s.routes = std::move(routes);
        s.value = v;
        return improved = true;
      };
      for (int a = 0; a < uavs_ && !improved; ++a)
        for (std::size_t i = 0; i < s.pois[a].size() && !improved; ++i)
          for (int b = 0; b < uavs_ && !improved; ++b) {
            if (b == a) continue;
            std::vector<int> pa = s.pois[a], pb = s.pois[b];
            pb.push_back(pa[i]);
            pa.erase(pa.begin() + static_cast<long>(i));
            take(a, std::move(pa), b, std::move(pb));
          }
      for (int a = 0; a < uavs_ && !improved; ++a)
        for (int b = a + 1; b < uavs_ && !improved; ++b)
          for (std::size_t i = 0; i < s.pois[a].size() && !improved; ++i)
            for (std::size_t j = 0; j < s.pois[b].size() && !improved; ++j) {
              std::vector<int> pa = s.pois[a], pb = s.pois[b];
              std::swap(pa[i], pb[j]);
              take(a, std::move(pa), b, std::move(pb));
            }
    }
  }

 private:
  const UavRoute& routed(int uav, std::vector<int> pois) {
    std::sort(pois.begin(), pois.end());
    auto [at, fresh] = known_.try_emplace({uav, pois});
    if (fresh) at->second = route_(uav, pois);
    return at->second;
  }

  int uavs_;
  const UavRouter& route_;
  std::map<std::pair<int, std::vector<int>>, UavRoute> known_;
};

}  // namespace

std::vector<UavRoute> assign_pois(int uavs, const std::vector<int>& sweep, const UavRouter& route, int improved) {
  AssignmentSearch search(uavs, route);
  const int n = static_cast<int>(sweep.size());
  std::vector<AssignmentSearch::Split> starts;
  for (int first = 0; first < (improved > 0 ? std::max(1, n) : 1); ++first) {
    std::vector<std::vector<int>> pois(uavs);
    for (int i = 0; i < n; ++i) pois[static_cast<std::size_t>(i) * uavs / n].push_back(sweep[(first + i) % n]);
    starts.push_back(search.split(std::move(pois)));
  }
  std::stable_sort(starts.begin(), starts.end(),
                   [](const auto& a, const auto& b) { return a.value.better_than(b.value); });
  starts.resize(std::min(starts.size(), static_cast<std::size_t>(std::max(1, improved))));
  if (improved > 0)
    for (auto& s : starts) search.improve(s);
  const auto best = std::min_element(starts.begin(), starts.end(),
                                     [](const auto& a, const auto& b) { return a.value.better_than(b.value); });
  return best->routes;
}

}  // namespace farlab
