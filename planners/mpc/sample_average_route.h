#pragma once

#include <vector>

#include "planners/mpc/member_problems.h"

namespace farlab {

// What flying a PoI order does over the members: the order's first `length` PoIs, each flown to
// on the member's fire at the earliest (a PoI lost or out of reach in a member is skipped
// there), then home.
struct OrderOutcome {
  int length = 0;
  int landed = 0;        // members in which the flight lands
  int rescued = 0;       // PoIs rescued, summed over the members in which it lands
  long long end = 0;     // the step of the last move home, summed over the same members
};

// The outcome of every prefix of `order` (PoI cells), from the empty one (home at once) to the
// whole order.
std::vector<OrderOutcome> judge_order(const MemberProblems& members, const std::vector<int>& order);

// The order a sample-average choice flies.
struct RouteChoice {
  std::vector<int> order;  // PoI cells
  OrderOutcome outcome;
  bool lands_enough = false;  // it lands in at least 1 - risk of the members
};

// Of every prefix of every order in `orders` (PoI cells), the one with the most rescues over the
// members among those landing in at least 1 - risk of them, ties home sooner on average; if none
// lands that often, the one that lands most often (the way home first).
RouteChoice choose_order(const MemberProblems& members, const std::vector<std::vector<int>>& orders, double risk);

// The most members whose flight may fail to land within a share `risk` of them.
int members_allowed_to_fail(int members, double risk);

}  // namespace farlab
