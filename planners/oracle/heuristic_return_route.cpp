#include "planners/oracle/heuristic_return_route.h"

#include <algorithm>

#include "planners/oracle/heuristic_route.h"
#include "planners/oracle/route_return.h"
#include "planners/route_moves.h"
#include "planners/route_perturbation.h"

namespace farlab {

namespace {

// Returns differ by sums of Eq. 13's halves and r_pow's steps; below this they are one return.
constexpr double kTie = 1e-9;

// A route being improved on its return: the first move that raises it is taken, until none does.
class ReturnSearch {
 public:
  ReturnSearch(const RouteProblem& problem, bool priority_first)
      : p_(problem), value_(problem), priority_(priority_first) {}

  bool valid(const std::vector<int>& order) const {
    return p_.lands(p_.length(order), static_cast<int>(order.size())) && (!priority_ || respects_priority(p_, order));
  }
  double value(const std::vector<int>& order) const { return value_.of(order); }

  void improve(std::vector<int>& order) const {
    double current = value(order);
    while (step(order, current)) {
    }
  }

 private:
  // Takes `trial` if it is valid and pays more.
  bool take(std::vector<int>& order, double& current, std::vector<int> trial) const {
    if (!valid(trial)) return false;
    const double v = value(trial);
    if (v <= current + kTie) return false;
    order = std::move(trial);
    current = v;
    return true;
  }

  bool step(std::vector<int>& order, double& current) const {
    const int n = static_cast<int>(order.size());
    std::vector<bool> in(p_.node_count(), false);
    for (int node : order) in[node] = true;
    for (int node = 1; node < p_.node_count(); ++node) {
      if (in[node]) continue;
      for (int at = 0; at <= n; ++at) {
        std::vector<int> trial = order;
        trial.insert(trial.begin() + at, node);
        if (take(order, current, std::move(trial))) return true;
      }
      for (int i = 0; i < n; ++i) {
        std::vector<int> trial = order;
        trial[i] = node;
        if (take(order, current, std::move(trial))) return true;
      }
    }
    for (int len = 1; len <= 3; ++len)
      for (int i = 0; i + len <= n; ++i)
        for (int at = 0; at <= n - len; ++at)
          for (bool reversed : {false, true})
            if ((at != i || reversed) && take(order, current, segment_moved(order, i, len, at, reversed))) return true;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        std::vector<int> trial = order;
        std::reverse(trial.begin() + i, trial.begin() + j + 1);
        if (take(order, current, std::move(trial))) return true;
      }
    for (int i = 0; i < n; ++i) {
      std::vector<int> trial = order;
      trial.erase(trial.begin() + i);
      if (take(order, current, std::move(trial))) return true;
    }
    return false;
  }

  const RouteProblem& p_;
  RouteReturn value_;
  bool priority_;
};

}  // namespace

Route heuristic_return_route(const RouteProblem& problem, bool priority_first, int restarts, Rng& rng) {
  const ReturnSearch search(problem, priority_first);
  std::vector<int> best = heuristic_route(problem, priority_first, restarts, rng).order;
  search.improve(best);
  if (!priority_first) {
    std::vector<int> risk_first = heuristic_route(problem, true, restarts, rng).order;
    search.improve(risk_first);
    if (search.value(risk_first) > search.value(best) + kTie) best = std::move(risk_first);
  }
  for (int restart = 0; restart < restarts && !best.empty(); ++restart) {
    std::vector<int> trial = perturbed(best, rng);
    if (!search.valid(trial)) continue;
    search.improve(trial);
    // Equal routes are taken too: the search walks a plateau instead of circling one route.
    if (search.value(trial) >= search.value(best) - kTie) best = std::move(trial);
  }
  Route route;
  route.length = problem.length(best);
  route.order = std::move(best);
  return route;
}

}  // namespace farlab
