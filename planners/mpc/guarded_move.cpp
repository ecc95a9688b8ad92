#include "planners/mpc/guarded_move.h"

#include "planners/mpc/sample_average_route.h"

namespace farlab {

namespace {

// A move judged over the members; sums are over the members in which the cell is reached.
struct MoveOutcome {
  Action action = Action::Land;
  int kept = 0;  // members keeping a way home after it
  long long home = 0;
  int reached = 0;  // members in which `target` is reached after it
  long long arrival = 0;
};

MoveOutcome judge_move(const Present& present, const MemberProblems& members, Action action, int to, int target) {
  const FieldDefinition& f = present.field();
  const EpisodeState& s = present.state();
  bool visit = false;
  for (int poi = 0; poi < f.poi_count(); ++poi)
    if (to != s.cell && present.waiting(poi) && present.poi_cell(poi) == to) visit = true;
  MoveOutcome out{.action = action};
  std::vector<int> arrival;
  for (int m = 0; m < members.size(); ++m) {
    const TimedProblem& p = members.problem(m);
    PoiSet routed;
    if (visit) routed.insert(members.candidate_at(m, to));
    p.earliest(to, s.steps + 1, routed, arrival);
    if (const int home = arrival[f.base_index()]; home >= 0 && p.lands(home, visit ? 1 : 0)) {
      ++out.kept;
      out.home += home;
    }
    if (arrival[target] >= 0) {
      ++out.reached;
      out.arrival += arrival[target];
    }
  }
  return out;
}

// Mean `a_sum / a_n` below `b_sum / b_n`, without dividing; a mean of nothing is the worst.
bool sooner(long long a_sum, int a_n, long long b_sum, int b_n) {
  if ((a_n == 0) != (b_n == 0)) return b_n == 0;
  return a_sum * b_n < b_sum * a_n;
}

bool better_move(const MoveOutcome& a, const MoveOutcome& b, int need) {
  const bool a_safe = a.kept >= need, b_safe = b.kept >= need;
  if (a_safe != b_safe) return a_safe;
  if (!a_safe) {
    if (a.kept != b.kept) return a.kept > b.kept;
    return sooner(a.home, a.kept, b.home, b.kept);
  }
  if (a.reached != b.reached) return a.reached > b.reached;
  return sooner(a.arrival, a.reached, b.arrival, b.reached);
}

}  // namespace

Action guarded_move(const Present& present, const MemberProblems& members, int target, double risk) {
  const FieldDefinition& f = present.field();
  const int at = present.state().cell;
  if (at == f.base_index() && target == at) return Action::Land;
  const int need = members.size() - members_allowed_to_fail(members.size(), risk);
  MoveOutcome best;
  bool any = false;
  for (Action a : {Action::North, Action::East, Action::South, Action::West, Action::Land}) {
    // Land on the base would end the flight short of `target`.
    if (a == Action::Land && at == f.base_index()) continue;
    const int to = a == Action::Land ? at : f.target(at, a);
    if (to < 0 || present.blocked(to)) continue;
    const MoveOutcome judged = judge_move(present, members, a, to, target);
    if (!any || better_move(judged, best, need)) {
      any = true;
      best = judged;
    }
  }
  return best.action;
}

}  // namespace farlab
