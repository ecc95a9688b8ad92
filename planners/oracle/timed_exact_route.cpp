#include <bit>
#include <cstdint>
#include <limits>

#include "planners/oracle/timed_route.h"

namespace farlab {

namespace {

constexpr int kNeverArrives = std::numeric_limits<int>::max();

PoiSet as_set(std::uint32_t mask) {
  PoiSet s;
  for (; mask; mask &= mask - 1) s.insert(std::countr_zero(mask));
  return s;
}

}  // namespace

TimedRoute exact_timed_route(const TimedProblem& problem, bool priority_first) {
  const int n = problem.candidate_count();
  const std::uint32_t full = (std::uint32_t{1} << n) - 1;
  const int base = problem.field().base_index();
  // Bit k may join only once every candidate of a higher class is in.
  std::uint32_t needed_before[kRiskCount] = {0, 0, 0};
  if (priority_first) {
    std::uint32_t high = 0, moderate = 0;
    for (int k = 0; k < n; ++k) {
      if (problem.candidate_risk(k) == Risk::High) high |= 1u << k;
      if (problem.candidate_risk(k) == Risk::Moderate) moderate |= 1u << k;
    }
    needed_before[static_cast<int>(Risk::Moderate)] = high;
    needed_before[static_cast<int>(Risk::Low)] = high | moderate;
  }

  // time[mask * n + last]: the earliest steps at which a flight from the start has visited
  // exactly `mask` and stands on `last`; previous[...] the candidate before `last`, or -1.
  std::vector<int> time(static_cast<std::size_t>(full + 1) * n, kNeverArrives);
  std::vector<std::int8_t> previous(time.size(), -1);
  TimedRoute best;
  std::uint32_t best_mask = 0;
  int best_last = -1;
  std::vector<int> arrival, through;
  const auto expand = [&](std::uint32_t mask, int last, int cell, int steps) {
    problem.earliest(cell, steps, as_set(mask), arrival);
    const int count = std::popcount(mask), home = arrival[base];
    const bool lands = home >= 0 && problem.lands(home, count);
    if (!lands) {
      // Visiting more only makes the way home later: a state that cannot land even flying
      // through every PoI never will. (The way home may lead through a PoI: a longer route.)
      problem.earliest_through(cell, steps, through);
      if (through[base] < 0 || !problem.lands(through[base], count)) return;
    } else if (best.end < 0 || count > std::popcount(best_mask) ||
               (count == std::popcount(best_mask) && home < best.end)) {
      best.end = home;
      best_mask = mask;
      best_last = last;
    }
    for (std::uint32_t open = full & ~mask; open; open &= open - 1) {
      const int next = std::countr_zero(open);
      const std::uint32_t need = needed_before[static_cast<int>(problem.candidate_risk(next))];
      const int at = arrival[problem.candidate_cell(next)];
      if (at < 0 || (mask & need) != need) continue;
      const std::size_t slot = static_cast<std::size_t>(mask | (std::uint32_t{1} << next)) * n + next;
      if (at < time[slot]) {
        time[slot] = at;
        previous[slot] = static_cast<std::int8_t>(last);
      }
    }
  };
  expand(0, -1, problem.start().cell, problem.start().steps);
  for (std::uint32_t mask = 1; mask <= full; ++mask)
    for (std::uint32_t in = mask; in; in &= in - 1) {
      const int last = std::countr_zero(in);
      const int steps = time[static_cast<std::size_t>(mask) * n + last];
      if (steps != kNeverArrives) expand(mask, last, problem.candidate_cell(last), steps);
    }

  for (std::uint32_t mask = best_mask; best_last >= 0;) {
    best.order.insert(best.order.begin(), best_last);
    const int before = previous[static_cast<std::size_t>(mask) * n + best_last];
    mask &= ~(std::uint32_t{1} << best_last);
    best_last = before;
  }
  return best;
}

}  // namespace farlab
