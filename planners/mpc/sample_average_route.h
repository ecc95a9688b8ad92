#pragma once

#include <vector>

#include "planners/mpc/member_problems.h"

namespace farlab {

// What flying a PoI order does over the members.
struct OrderOutcome {
  int landed = 0;     // members in which the flight lands
  int rescued = 0;    // PoIs rescued, summed over the members in which it lands
  long long end = 0;  // the step of the last move home, summed over the same members
};

// The order (PoI cells) flown on each member's fire, each PoI at the earliest, then home. The
// first leg is the decision at hand and is flown in every member; past it each PoI is taken
// only where the flight still comes home from it (a later decision, on the fire seen by then).
// A PoI lost before the flight reaches it is skipped.
OrderOutcome judge_order(const MemberProblems& members, const std::vector<int>& order);

// The order a sample-average choice flies.
struct RouteChoice {
  std::vector<int> order;  // PoI cells
  OrderOutcome outcome;
  bool lands_enough = false;  // it lands in at least 1 - risk of the members
};

// Of `orders` (PoI cells), the one with the most rescues over the members among those landing
// in at least 1 - risk of them, ties home sooner on average; if none lands that often, the one
// that lands most often (the way home first).
RouteChoice choose_order(const MemberProblems& members, const std::vector<std::vector<int>>& orders, double risk);

// The most members whose flight may fail to land within a share `risk` of them.
int members_allowed_to_fail(int members, double risk);

}  // namespace farlab
