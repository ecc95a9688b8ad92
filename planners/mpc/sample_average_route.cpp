#include "planners/mpc/sample_average_route.h"

#include <cmath>

namespace farlab {

namespace {

// Whether `a` is a better choice than `b`, both judged on the same members; exact, on sums.
bool better_choice(const OrderOutcome& a, const OrderOutcome& b, int need) {
  const bool a_enough = a.landed >= need, b_enough = b.landed >= need;
  if (a_enough != b_enough) return a_enough;
  if (!a_enough && a.landed != b.landed) return a.landed > b.landed;
  if (a.rescued != b.rescued) return a.rescued > b.rescued;
  // Mean landing step, compared without dividing: end_a / landed_a < end_b / landed_b.
  return a.end * b.landed < b.end * a.landed;
}

}  // namespace

int members_allowed_to_fail(int members, double risk) {
  return static_cast<int>(std::floor(risk * members));
}

std::vector<OrderOutcome> judge_order(const MemberProblems& members, const std::vector<int>& order) {
  const int n = static_cast<int>(order.size());
  std::vector<OrderOutcome> prefixes(n + 1);
  for (int j = 0; j <= n; ++j) prefixes[j].length = j;
  std::vector<int> arrival;
  for (int m = 0; m < members.size(); ++m) {
    const TimedProblem& p = members.problem(m);
    const int base = p.field().base_index();
    int cell = p.start().cell, visits = 0;
    PoiSet routed;
    p.earliest(cell, p.start().steps, routed, arrival);
    for (int j = 0;; ++j) {
      // Each BFS from where the flight stands gives both the way home now and the next leg.
      if (const int home = arrival[base]; home >= 0 && p.lands(home, visits)) {
        ++prefixes[j].landed;
        prefixes[j].rescued += visits;
        prefixes[j].end += home;
      }
      if (j == n) break;
      const int k = members.candidate_at(m, order[j]);
      if (k < 0 || arrival[order[j]] < 0) continue;
      const int steps = arrival[order[j]];
      cell = order[j];
      routed.insert(k);
      ++visits;
      p.earliest(cell, steps, routed, arrival);
    }
  }
  return prefixes;
}

RouteChoice choose_order(const MemberProblems& members, const std::vector<std::vector<int>>& orders, double risk) {
  const int need = members.size() - members_allowed_to_fail(members.size(), risk);
  RouteChoice best;
  bool any = false;
  for (const std::vector<int>& order : orders)
    for (const OrderOutcome& prefix : judge_order(members, order))
      if (!any || better_choice(prefix, best.outcome, need)) {
        any = true;
        best.order.assign(order.begin(), order.begin() + prefix.length);
        best.outcome = prefix;
      }
  best.lands_enough = any && best.outcome.landed >= need;
  return best;
}

}  // namespace farlab
