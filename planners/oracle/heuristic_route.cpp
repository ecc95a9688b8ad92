#include "planners/oracle/heuristic_route.h"

#include <algorithm>

#include "planners/route_moves.h"
#include "planners/route_perturbation.h"

namespace farlab {

namespace {

// A route being improved: the tour is base, order..., base.
class LocalSearch {
 public:
  LocalSearch(const RouteProblem& problem, bool priority_first) : p_(problem), priority_(priority_first) {}

  bool valid(const std::vector<int>& order) const {
    return p_.lands(p_.length(order), static_cast<int>(order.size())) && (!priority_ || respects_priority(p_, order));
  }

  // Adds the cheapest feasible insertion until none is left.
  void insert_greedily(std::vector<int>& order) const {
    for (;;) {
      std::vector<bool> in(p_.node_count(), false);
      for (int node : order) in[node] = true;
      int best_node = -1, best_at = 0, best_added = 0;
      const int base_length = p_.length(order);
      for (int node = 1; node < p_.node_count(); ++node) {
        if (in[node]) continue;
        for (int at = 0; at <= static_cast<int>(order.size()); ++at) {
          const int before = at == 0 ? 0 : order[at - 1];
          const int after = at == static_cast<int>(order.size()) ? 0 : order[at];
          const int added = dist(before, node) + dist(node, after) - dist(before, after);
          if (best_node >= 0 && added >= best_added) continue;
          if (!p_.lands(base_length + added, static_cast<int>(order.size()) + 1)) continue;
          if (priority_) {
            std::vector<int> trial = order;
            trial.insert(trial.begin() + at, node);
            if (!respects_priority(p_, trial)) continue;
          }
          best_node = node;
          best_at = at;
          best_added = added;
        }
      }
      if (best_node < 0) return;
      order.insert(order.begin() + best_at, best_node);
    }
  }

  // 2-opt and Or-opt moves until the tour is locally shortest.
  void shorten(std::vector<int>& order) const {
    for (bool improved = true; improved;) {
      improved = false;
      const int n = static_cast<int>(order.size());
      const auto node = [&](int i) { return i < 0 || i >= n ? 0 : order[i]; };
      // 2-opt: reverse order[i..j].
      for (int i = 0; i < n && !improved; ++i)
        for (int j = i + 1; j < n && !improved; ++j) {
          const int delta = dist(node(i - 1), node(j)) + dist(node(i), node(j + 1)) - dist(node(i - 1), node(i)) -
                            dist(node(j), node(j + 1));
          if (delta >= 0) continue;
          std::vector<int> trial = order;
          std::reverse(trial.begin() + i, trial.begin() + j + 1);
          if (priority_ && !respects_priority(p_, trial)) continue;
          order = std::move(trial);
          improved = true;
        }
      // Or-opt: move a segment of 1 to 3 PoIs elsewhere, either way round. Distances are
      // symmetric (BFS on the grid), so a segment is as long either way round and each move's
      // change of length is a sum of four distances.
      for (int len = 1; len <= 3 && !improved; ++len)
        for (int i = 0; i + len <= n && !improved; ++i) {
          const int first = order[i], last = order[i + len - 1];
          const int gain = dist(node(i - 1), first) + dist(last, node(i + len)) - dist(node(i - 1), node(i + len));
          // `at` counts positions in the route without the segment: between rest[at - 1] and rest[at].
          const auto rest = [&](int k) { return node(k < i ? k : k + len); };
          for (int at = 0; at <= n - len && !improved; ++at)
            for (bool reversed : {false, true}) {
              if (at == i && !reversed) continue;
              const int a = reversed ? last : first, b = reversed ? first : last;
              const int before = rest(at - 1), after = rest(at);
              if (dist(before, a) + dist(b, after) - dist(before, after) - gain >= 0) continue;
              std::vector<int> trial = segment_moved(order, i, len, at, reversed);
              if (priority_ && !respects_priority(p_, trial)) continue;
              order = std::move(trial);
              improved = true;
              break;
            }
        }
    }
  }

  // Replaces one routed PoI by one left out when that shortens the tour, which may make room
  // for further insertions.
  bool exchange(std::vector<int>& order) const {
    std::vector<bool> in(p_.node_count(), false);
    for (int node : order) in[node] = true;
    const int n = static_cast<int>(order.size()), current = p_.length(order);
    for (int i = 0; i < n; ++i) {
      const int before = i == 0 ? 0 : order[i - 1], after = i + 1 == n ? 0 : order[i + 1];
      const int out = dist(before, order[i]) + dist(order[i], after);
      for (int node = 1; node < p_.node_count(); ++node) {
        if (in[node] || dist(before, node) + dist(node, after) >= out) continue;
        std::vector<int> trial = order;
        trial[i] = node;
        if (!p_.lands(current - out + dist(before, node) + dist(node, after), n) ||
            (priority_ && !respects_priority(p_, trial)))
          continue;
        order = std::move(trial);
        return true;
      }
    }
    return false;
  }

  void improve(std::vector<int>& order) const {
    do {
      shorten(order);
      insert_greedily(order);
    } while (exchange(order));
  }

 private:
  int dist(int a, int b) const { return p_.distance[a][b]; }
  const RouteProblem& p_;
  bool priority_;
};

Route as_route(const RouteProblem& p, std::vector<int> order) {
  Route r;
  r.length = p.length(order);
  r.order = std::move(order);
  return r;
}

}  // namespace

Route heuristic_route(const RouteProblem& problem, bool priority_first, int restarts, Rng& rng) {
  LocalSearch search(problem, priority_first);
  std::vector<int> order;
  search.improve(order);
  Route best = as_route(problem, order);
  for (int restart = 0; restart < restarts && !best.order.empty(); ++restart) {
    // Perturb the best route and rebuild around the gap.
    std::vector<int> trial = perturbed(best.order, rng);
    if (!search.valid(trial)) continue;
    search.improve(trial);
    Route candidate = as_route(problem, std::move(trial));
    // Equal routes are taken too: the search walks a plateau instead of circling one route.
    if (search.valid(candidate.order) && !best.better_than(candidate)) best = std::move(candidate);
  }
  return best;
}

}  // namespace farlab
