#include "planners/oracle/exact_return_route.h"

#include <algorithm>
#include <bit>
#include <cstdint>

#include "planners/oracle/class_gate.h"
#include "planners/oracle/leg_lengths.h"
#include "planners/oracle/route_return.h"

namespace farlab {

namespace {

// A route into a state: its visit rewards (Eq. 13) in halves and its moves from the base.
struct Label {
  std::uint32_t halves = 0;
  std::uint32_t length = 0;
};

}  // namespace

Route exact_return_route(const RouteProblem& problem, LegLengths& legs, bool priority_first) {
  const int n = static_cast<int>(problem.candidates.size());
  const std::uint32_t masks = std::uint32_t{1} << n;
  const std::size_t states = static_cast<std::size_t>(masks) * n;  // state mask * n + last; node k + 1 is bit k
  const auto& d = problem.distance;
  const ClassGate gate(problem, priority_first);
  const RouteReturn value(problem);
  std::uint32_t low = 0;
  for (int k = 0; k < n; ++k)
    if (problem.risk(k + 1) == Risk::Low) low |= 1u << k;
  const auto gain = [&](std::uint32_t before, int last) {
    return value.visit_halves(last + 1, std::popcount(before & low));
  };

  // The most moves a flight visiting k PoIs may fly and still land: route_lands, once per k.
  std::vector<int> longest(n + 1, -1);
  for (int k = 0; k <= n; ++k) {
    int low = -1, high = 1;  // lands(low, k) or low < 0; not lands(high, k)
    for (; high < (1 << 30) && problem.lands(high, k); high *= 2) low = high;
    while (high - low > 1) {
      const int middle = low + (high - low) / 2;
      if (problem.lands(middle, k))
        low = middle;
      else
        high = middle;
    }
    longest[k] = low;
  }
  const auto lands = [&](std::uint32_t length, int count) { return static_cast<int>(length) <= longest[count]; };

  // The labels of a state are pool[first[state], first[state + 1]); states fill in index order,
  // and a state's predecessors (its mask less one PoI) come before it.
  std::vector<std::uint32_t> first(states + 1, 0);
  std::vector<Label> pool, fresh;
  double best = 0;  // landing at once
  std::size_t best_state = states;
  Label best_label;
  for (std::uint32_t mask = 0; mask < masks; ++mask) {
    const int count = std::popcount(mask);
    for (int last = 0; last < n; ++last) {
      const std::size_t state = static_cast<std::size_t>(mask) * n + last;
      const std::uint32_t rest = mask & ~(std::uint32_t{1} << last);
      if ((mask >> last & 1) && gate.allows(rest, last)) {
        const std::uint32_t paid = gain(rest, last);
        // The way home that crosses no waiting PoI; but one that crosses some is no shorter than
        // the distance, so a route that cannot get home by the distance now never will.
        const int home = legs.steps(LegLengths::in(mask), last + 1, 0);
        fresh.clear();
        const auto offer = [&](Label l) {
          if (lands(l.length + d[last + 1][0], count)) fresh.push_back(l);
        };
        if (rest == 0)
          if (const int leg = legs.steps(LegLengths::in(0), 0, last + 1); leg >= 0)
            offer({paid, static_cast<std::uint32_t>(leg)});
        for (std::uint32_t open = rest; open; open &= open - 1) {
          const int p = std::countr_zero(open);
          const int leg = legs.steps(LegLengths::in(rest), p + 1, last + 1);
          if (leg < 0) continue;
          const std::size_t from = static_cast<std::size_t>(rest) * n + p;
          for (std::uint32_t i = first[from]; i < first[from + 1]; ++i)
            offer({pool[i].halves + paid, pool[i].length + static_cast<std::uint32_t>(leg)});
        }
        // Shortest first: a route is kept when it pays more than every shorter one.
        std::sort(fresh.begin(), fresh.end(), [](const Label& a, const Label& b) {
          return a.length != b.length ? a.length < b.length : a.halves > b.halves;
        });
        for (const Label& l : fresh) {
          if (pool.size() > first[state] && l.halves <= pool.back().halves) continue;
          pool.push_back(l);
          if (home < 0 || !lands(l.length + home, count)) continue;
          if (const double r = value.of(l.halves, count, static_cast<int>(l.length) + home); r > best) {
            best = r;
            best_state = state;
            best_label = l;
          }
        }
      }
      first[state + 1] = static_cast<std::uint32_t>(pool.size());
    }
  }

  // Walk back: a label of a predecessor that, with the last leg and visit, gives the label.
  Route route;
  if (best_state == states) return route;
  std::uint32_t mask = static_cast<std::uint32_t>(best_state / n);
  int last = static_cast<int>(best_state % n);
  Label l = best_label;
  route.length = static_cast<int>(l.length) + legs.steps(LegLengths::in(mask), last + 1, 0);
  for (;;) {
    route.order.insert(route.order.begin(), last + 1);
    const std::uint32_t rest = mask & ~(std::uint32_t{1} << last);
    if (rest == 0) break;
    const std::uint32_t paid = gain(rest, last);
    int previous = -1;
    for (std::uint32_t open = rest; open && previous < 0; open &= open - 1) {
      const int p = std::countr_zero(open);
      const int leg = legs.steps(LegLengths::in(rest), p + 1, last + 1);
      const std::size_t from = static_cast<std::size_t>(rest) * n + p;
      for (std::uint32_t i = first[from]; i < first[from + 1] && leg >= 0; ++i)
        if (pool[i].halves + paid == l.halves && pool[i].length + static_cast<std::uint32_t>(leg) == l.length) {
          previous = p;
          l = pool[i];
          break;
        }
    }
    mask = rest;
    last = previous;
  }
  return route;
}

}  // namespace farlab
