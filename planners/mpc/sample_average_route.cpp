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

int members_allowed_to_fail(int members, double risk) { return static_cast<int>(std::floor(risk * members)); }

OrderOutcome judge_order(const MemberProblems& members, const std::vector<int>& order) {
  OrderOutcome out;
  std::vector<int> arrival, after;
  for (int m = 0; m < members.size(); ++m) {
    const TimedProblem& p = members.problem(m);
    const int base = p.field().base_index();
    int visits = 0;
    PoiSet routed;
    p.earliest(p.start().cell, p.start().steps, routed, arrival);
    for (std::size_t j = 0; j < order.size(); ++j) {
      // Lost before the flight gets there, in this member.
      if (arrival[order[j]] < 0) continue;
      PoiSet then = routed;
      then.insert(members.candidate_at(m, order[j]));
      p.earliest(order[j], arrival[order[j]], then, after);
      // Past the first leg the flight is a later decision, made on the fire seen by then: it
      // takes a PoI only if it can still come home from it in this member.
      if (j > 0 && !(after[base] >= 0 && p.lands(after[base], visits + 1))) continue;
      routed = then;
      ++visits;
      arrival.swap(after);
    }
    if (const int home = arrival[base]; home >= 0 && p.lands(home, visits)) {
      ++out.landed;
      out.rescued += visits;
      out.end += home;
    }
  }
  return out;
}

RouteChoice choose_order(const MemberProblems& members, const std::vector<std::vector<int>>& orders, double risk) {
  const int need = members.size() - members_allowed_to_fail(members.size(), risk);
  RouteChoice best;
  bool any = false;
  for (const std::vector<int>& order : orders)
    if (const OrderOutcome judged = judge_order(members, order); !any || better_choice(judged, best.outcome, need)) {
      any = true;
      best.order = order;
      best.outcome = judged;
    }
  best.lands_enough = best.outcome.landed >= need;
  return best;
}

}  // namespace farlab
