#include "planners/oracle/heuristic_return_route.h"

#include <algorithm>
#include <limits>

#include "planners/oracle/heuristic_route.h"
#include "planners/oracle/leg_lengths.h"
#include "planners/oracle/route_return.h"
#include "planners/route_flight.h"
#include "planners/route_moves.h"
#include "planners/route_perturbation.h"

namespace farlab {

namespace {

// Returns differ by sums of Eq. 13's halves and r_pow's steps; below this they are one return.
constexpr double kTie = 1e-9;
constexpr double kNever = -std::numeric_limits<double>::infinity();

// A route being improved on its return: the first move that raises it is taken, until none does.
class ReturnSearch {
 public:
  ReturnSearch(const RouteProblem& problem, bool priority_first)
      : p_(problem), legs_(problem), value_(problem), priority_(priority_first) {}

  // The return of the order's flight, or kNever if it does not land or breaks the priority rule.
  double value(const std::vector<int>& order) {
    const int length = legs_.length(order);
    if (length < 0 || !p_.lands(length, static_cast<int>(order.size())) || (priority_ && !respects_priority(p_, order)))
      return kNever;
    return value_.of(order, length);
  }
  int length(const std::vector<int>& order) { return legs_.length(order); }

  void improve(std::vector<int>& order) {
    double current = value(order);
    while (step(order, current)) {
    }
  }

 private:
  // Takes `trial` if it pays more.
  bool take(std::vector<int>& order, double& current, std::vector<int> trial) {
    const double v = value(trial);
    if (v <= current + kTie) return false;
    order = std::move(trial);
    current = v;
    return true;
  }

  bool step(std::vector<int>& order, double& current) {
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
  LegLengths legs_;
  RouteReturn value_;
  bool priority_;
};

// The PoI nodes in the order route_actions' flight through `order` visits them.
std::vector<int> flown_order(const RouteProblem& problem, const FlightPaths& paths, const std::vector<int>& order) {
  const Field& f = *problem.field;
  std::vector<int> pois, node_of(f.poi_count(), -1), out;
  for (int node : order) pois.push_back(problem.candidates[node - 1]);
  for (int node = 1; node < problem.node_count(); ++node) node_of[problem.candidates[node - 1]] = node;
  EpisodeState s = start_episode(f);
  for (Action a : route_actions(f, paths, pois)) {
    if (s.done()) break;
    // A PoI met on the way lies on a route that lands, so it is a candidate.
    if (const StepResult r = step(f, s, a); r.poi >= 0 && node_of[r.poi] > 0) out.push_back(node_of[r.poi]);
  }
  return out;
}

}  // namespace

Route heuristic_return_route(const RouteProblem& problem, bool priority_first, int restarts, Rng& rng) {
  ReturnSearch search(problem, priority_first);
  // Local optima of the return lie far apart: the search starts from several most-PoIs routes
  // (the first local optimum, the iterated one, and risk first) and keeps the best it climbs to.
  std::vector<std::vector<int>> starts = {heuristic_route(problem, priority_first, 0, rng).order,
                                          heuristic_route(problem, priority_first, restarts, rng).order};
  if (!priority_first) starts.push_back(heuristic_route(problem, true, restarts, rng).order);
  // Each also as route_actions flies it, meeting PoIs on the way: the oracle's own flight is
  // among the starts, so the result never earns less than it.
  const FlightPaths paths(*problem.field);
  for (std::size_t i = 0, n = starts.size(); i < n; ++i) starts.push_back(flown_order(problem, paths, starts[i]));
  std::vector<int> best;  // the empty route lands
  for (std::vector<int>& start : starts) {
    search.improve(start);
    if (search.value(start) > search.value(best) + kTie) best = std::move(start);
  }
  // The moves on the return cost more than on the length: a tenth as many kicks.
  for (int restart = 0; restart < restarts / 10 && !best.empty(); ++restart) {
    std::vector<int> trial = perturbed(best, rng);
    if (search.value(trial) == kNever) continue;
    search.improve(trial);
    // Equal routes are taken too: the search walks a plateau instead of circling one route.
    if (search.value(trial) >= search.value(best) - kTie) best = std::move(trial);
  }
  Route route;
  route.length = search.length(best);
  route.order = std::move(best);
  return route;
}

}  // namespace farlab
