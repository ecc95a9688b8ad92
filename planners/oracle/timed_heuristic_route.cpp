#include <algorithm>

#include "planners/oracle/priority_order.h"
#include "planners/oracle/timed_route.h"

namespace farlab {

namespace {

// Routes timed on the fire: each leg starts where and when the previous one arrived.
class TimedSearch {
 public:
  TimedSearch(const TimedProblem& problem, bool priority_first) : p_(problem), priority_(priority_first) {}

  // The timed route flying `order`, or one with end -1 if some PoI is out of reach in time or
  // the UAV cannot land after it.
  TimedRoute fly(const std::vector<int>& order) const {
    TimedRoute r;
    if (priority_ && !respects_timed_priority(p_, order)) return r;
    const Stand at = stand_after(order);
    if (at.steps < 0) return r;
    p_.earliest(at.cell, at.steps, at.routed, arrival_);
    const int home = arrival_[p_.field().base_index()];
    if (home >= 0 && p_.lands(home, static_cast<int>(order.size()))) r.end = home;
    r.order = order;
    return r;
  }

  // From `order`, the earliest reachable PoI that still lets the UAV home, again and again.
  TimedRoute nearest_first(std::vector<int> order) const {
    TimedRoute best = fly(order);
    for (bool grown = true; grown;) {
      grown = false;
      const Stand at = stand_after(order);
      p_.earliest(at.cell, at.steps, at.routed, arrival_);
      std::vector<std::pair<int, int>> reach;  // (arrival, candidate)
      for (int k = 0; k < p_.candidate_count(); ++k)
        if (!at.routed.contains(k) && arrival_[p_.candidate_cell(k)] >= 0)
          reach.emplace_back(arrival_[p_.candidate_cell(k)], k);
      std::sort(reach.begin(), reach.end());
      for (auto [at, k] : reach) {
        order.push_back(k);
        if (TimedRoute r = fly(order); r.end >= 0) {
          best = std::move(r);
          grown = true;
          break;
        }
        order.pop_back();
      }
    }
    return best;
  }

  // First-improvement moves until none helps: insert a PoI left out, move one elsewhere,
  // replace one by one left out.
  void improve(TimedRoute& best) const {
    for (bool improved = true; improved;) {
      improved = false;
      const auto take = [&](std::vector<int> order) {
        TimedRoute r = fly(order);
        if (r.end < 0 || !r.better_than(best)) return false;
        best = std::move(r);
        return improved = true;
      };
      std::vector<bool> in(p_.candidate_count(), false);
      for (int k : best.order) in[k] = true;
      const std::vector<int> order = best.order;
      const int m = static_cast<int>(order.size());
      for (int k = 0; k < p_.candidate_count() && !improved; ++k)
        for (int at = 0; at <= m && !in[k] && !improved; ++at) {
          std::vector<int> trial = order;
          trial.insert(trial.begin() + at, k);
          take(std::move(trial));
        }
      for (int i = 0; i < m && !improved; ++i)
        for (int at = 0; at < m && !improved; ++at) {
          if (at == i) continue;
          std::vector<int> trial = order;
          trial.erase(trial.begin() + i);
          trial.insert(trial.begin() + at, order[i]);
          take(std::move(trial));
        }
      for (int i = 0; i < m && !improved; ++i)
        for (int k = 0; k < p_.candidate_count() && !improved; ++k) {
          if (in[k]) continue;
          std::vector<int> trial = order;
          trial[i] = k;
          take(std::move(trial));
        }
    }
  }

 private:
  // Where and when flying `order` from the start ends, and what it has visited; steps -1 if
  // some PoI of it is out of reach in time.
  struct Stand {
    int cell, steps;
    PoiSet routed;
  };
  Stand stand_after(const std::vector<int>& order) const {
    Stand at{p_.start().cell, p_.start().steps, {}};
    for (int k : order) {
      p_.earliest(at.cell, at.steps, at.routed, arrival_);
      at.cell = p_.candidate_cell(k);
      at.steps = arrival_[at.cell];
      if (at.steps < 0) return at;
      at.routed.insert(k);
    }
    return at;
  }

  const TimedProblem& p_;
  bool priority_;
  mutable std::vector<int> arrival_;
};

}  // namespace

bool respects_timed_priority(const TimedProblem& problem, const std::vector<int>& order) {
  return higher_classes_first(0, problem.candidate_count(), order, [&](int k) { return problem.candidate_risk(k); });
}

TimedRoute greedy_timed_route(const TimedProblem& problem, bool priority_first) {
  return TimedSearch(problem, priority_first).nearest_first({});
}

TimedRoute heuristic_timed_route(const TimedProblem& problem, bool priority_first) {
  const TimedSearch search(problem, priority_first);
  // One start from each first PoI (and one from the nearest), each to a local optimum.
  TimedRoute best = search.nearest_first({});
  if (best.end >= 0) search.improve(best);
  for (int first = 0; first < problem.candidate_count() && best.end >= 0; ++first) {
    TimedRoute trial = search.nearest_first({first});
    if (trial.end < 0) continue;
    search.improve(trial);
    if (trial.better_than(best)) best = std::move(trial);
  }
  return best;
}

}  // namespace farlab
