// The oracle on a fleet (SPEC section 10): the fleet's routes planned at train() time, flown
// without one UAV in another's way, and replayed.
#include <algorithm>
#include <numeric>

#include "planners/oracle/fleet_flight.h"
#include "planners/oracle/fleet_routes.h"
#include "planners/oracle/oracle_planner.h"
#include "planners/oracle/timed_route.h"

namespace farlab {

namespace {

// Orders of `uavs` to try: every one up to `most` UAVs, else the rotations of UAV order and of
// its reverse.
std::vector<std::vector<int>> orders_of(const std::vector<int>& uavs, std::size_t most) {
  std::vector<std::vector<int>> out;
  std::vector<int> order = uavs;
  if (uavs.size() <= most) {
    do out.push_back(order);
    while (std::next_permutation(order.begin(), order.end()));
    return out;
  }
  for (int reversed = 0; reversed < 2; ++reversed) {
    for (std::size_t r = 0; r < order.size(); ++r) {
      out.push_back(order);
      std::rotate(order.begin(), order.begin() + 1, order.end());
    }
    std::reverse(order.begin(), order.end());
  }
  return out;
}

// The most PoIs of one UAV the timed routes of the fleet's search take exactly.
constexpr int kMostTimedExactPerUav = 10;

}  // namespace

void OraclePlanner::plan_fleet() {
  const Field& f = field();
  const int k = f.fleet_size();
  const bool timed = f.dynamic() && (params_.forecast || params_.replan);
  // The lone flight with the other UAVs landing at once: never worse than the lone oracle's.
  std::vector<JointAction> best_flight;
  for (Action a : actions_) {
    JointAction j;
    j.fill(Action::Land);
    j[0] = a;
    best_flight.push_back(j);
  }
  FleetValue best = fleet_value(replay_fleet(f, best_flight));
  const auto consider = [&](std::vector<JointAction> flight) {
    const FleetValue v = fleet_value(replay_fleet(f, flight));
    if (!v.better_than(best)) return;
    best = v;
    best_flight = std::move(flight);
  };
  std::vector<int> all(static_cast<std::size_t>(k));
  std::iota(all.begin(), all.end(), 0);

  if (!timed) {
    // On a dynamic field without timed routes: the plan on the fire of the start, flown as it is.
    const RouteProblem problem(f);
    const StaticFleetRoutes plan = static_fleet_routes(problem, k, params_.fleet_exact_limit, params_.restarts, seed_);
    // The longest route moves first in each joint step, where the others are least in its way.
    std::vector<UavRoute> routes = plan.routes;
    std::stable_sort(routes.begin(), routes.end(), [](const UavRoute& a, const UavRoute& b) { return a.steps > b.steps; });
    const FleetState start(f);
    std::vector<int> fire;
    if (f.dynamic()) fire = fire_of_now(Present(f, start.view(0)));
    // On the base the UAVs are alike: any of them may fly any route, and which one moves first
    // in a joint step and which gives way matter apart.
    for (const std::vector<int>& uav_of : orders_of(all, 3)) {
      std::vector<std::vector<int>> orders(routes.size());
      for (std::size_t i = 0; i < routes.size(); ++i) orders[uav_of[i]] = routes[i].order;
      for (const std::vector<int>& order : orders_of(all, uav_of == all ? 4 : 3))
        consider(fly_routes(f, start, fire, orders, order));
    }
    adopt_fleet(best_flight, plan.bound && !f.dynamic() && best == *plan.bound);
    return;
  }

  // A timed plan from the start and, where the lone oracle plans again (replan, flee), from each
  // tick.
  const bool again = params_.replan || f.flee();
  std::vector<JointAction> flight;
  FleetState s(f);
  while (!s.done()) {
    const int tick = s.shared().tick;
    for (const JointAction& j : timed_fleet_plan(s, false)) {
      flight.push_back(j);
      step(f, s, j);
      if (s.done() || (again && s.shared().tick != tick)) break;
    }
  }
  consider(std::move(flight));
  adopt_fleet(best_flight, false);
}

std::vector<JointAction> OraclePlanner::timed_fleet_plan(const FleetState& s, bool quick) const {
  // The PoIs split among the UAVs still flying, each UAV's timed route through its own.
  const Field& f = field();
  std::vector<int> flying, waiting;
  for (int u = 0; u < s.size(); ++u)
    if (s.uav(u).flying()) flying.push_back(u);
  const EpisodeState shared = s.view(flying.front());
  const Present now(f, shared);
  for (int poi = 0; poi < f.poi_count(); ++poi)
    if (now.waiting(poi)) waiting.push_back(poi);
  const std::vector<int> fire = planning_fire(now);
  const int exact_limit = std::min(params_.exact_limit, kMostTimedExactPerUav);
  const UavRouter route = [&](int i, const std::vector<int>& pois) {
    PoiSet only;
    for (int poi : pois) only.insert(poi);
    const EpisodeState view = s.view(flying[i]);
    const TimedProblem problem(Present(f, view), fire, TimedProblem::Candidates::Landing, &only);
    const TimedRoute r = quick ? greedy_timed_route(problem, false) : timed_route(problem, false, exact_limit);
    UavRoute out{{}, r.end < 0 ? kNoFlight : r.end + 1 - s.steps()};
    for (int c : r.order) out.order.push_back(problem.candidate_poi(c));
    return out;
  };
  const std::vector<UavRoute> routes =
      assign_pois(static_cast<int>(flying.size()), sweep_order(f, now, waiting), route, quick ? 0 : 3);
  std::vector<std::vector<int>> orders(static_cast<std::size_t>(s.size()));
  for (std::size_t i = 0; i < flying.size(); ++i) orders[flying[i]] = routes[i].order;
  std::vector<JointAction> plan;
  FleetValue plan_value;
  for (const std::vector<int>& order : quick ? std::vector<std::vector<int>>{flying} : orders_of(flying, 4)) {
    std::vector<JointAction> trial = fly_routes(f, s, fire, orders, order);
    const FleetValue v = fleet_value_from(f, s, trial);
    if (plan.empty() || v.better_than(plan_value)) {
      plan = std::move(trial);
      plan_value = v;
    }
  }
  return plan;
}

void OraclePlanner::adopt_fleet(const std::vector<JointAction>& actions, bool exact) {
  fleet_flight_ = replay_fleet(field(), actions);
  fleet_exact_ = exact;
}

JointAction OraclePlanner::act_fleet(const FleetPresent& present) const {
  const FleetState& s = present.fleet();
  const auto at = static_cast<std::size_t>(s.steps());
  if (!fleet() || s.size() != field().fleet_size()) return Planner::act_fleet(present);
  const EpisodeState view = s.view(0);
  if (at < fleet_flight_.actions.size() && fleet_flight_.states[at] == s && fire_as_planned(present.present(view)))
    return fleet_flight_.actions[at];
  // Off the planned flight on a spreading fire: the first joint step of a quick plan from here,
  // on the fire as this oracle sees it, clear of the UAVs' ways.
  if (field().dynamic() && (params_.forecast || params_.replan)) return timed_fleet_plan(s, true).front();
  return Planner::act_fleet(present);
}

}  // namespace farlab
