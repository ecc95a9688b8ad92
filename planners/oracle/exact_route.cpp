#include "planners/oracle/exact_route.h"

#include <bit>
#include <cstdint>

#include "planners/oracle/class_gate.h"

namespace farlab {

Route exact_route(const RouteProblem& problem, bool priority_first) {
  const int n = static_cast<int>(problem.candidates.size());
  const std::uint32_t full = (std::uint32_t{1} << n) - 1;
  const auto& d = problem.distance;  // node k + 1 is bit k
  const ClassGate gate(problem, priority_first);
  const auto allowed = [&](std::uint32_t mask, int k) { return gate.allows(mask, k); };

  // best[mask * n + last]: fewest steps from the base visiting exactly `mask`, ending at `last`.
  std::vector<std::uint16_t> best(static_cast<std::size_t>(full + 1) * n, kUnreachedSteps);
  for (int k = 0; k < n; ++k)
    if (allowed(0, k)) best[(std::size_t{1} << k) * n + k] = static_cast<std::uint16_t>(d[0][k + 1]);

  Route route;  // the empty route: land at once
  int best_count = 0, best_length = 0;
  std::uint32_t best_mask = 0;
  int best_last = -1;
  for (std::uint32_t mask = 1; mask <= full; ++mask) {
    const int count = std::popcount(mask);
    for (int last = 0; last < n; ++last) {
      const std::uint16_t here = best[static_cast<std::size_t>(mask) * n + last];
      if (here == kUnreachedSteps) continue;
      const int home = here + d[last + 1][0];
      // Adding PoIs only lengthens the flight and adds visits: a state that cannot get home
      // now never will.
      if (!problem.lands(home, count)) continue;
      if (count > best_count || (count == best_count && home < best_length)) {
        best_count = count;
        best_length = home;
        best_mask = mask;
        best_last = last;
      }
      const int* leg = d[last + 1].data() + 1;  // leg[next]: steps from `last` to `next`
      std::uint16_t* row = best.data();
      for (std::uint32_t open = full & ~mask; open; open &= open - 1) {
        const int next = std::countr_zero(open);
        if (priority_first && !allowed(mask, next)) continue;
        const int length = here + leg[next];
        std::uint16_t& slot = row[static_cast<std::size_t>(mask | (std::uint32_t{1} << next)) * n + next];
        if (length < slot) slot = static_cast<std::uint16_t>(length);
      }
    }
  }

  // Walk back through the table: a predecessor whose steps plus the leg give the entry.
  std::uint32_t mask = best_mask;
  int last = best_last;
  while (last >= 0) {
    route.order.insert(route.order.begin(), last + 1);
    const int here = best[static_cast<std::size_t>(mask) * n + last];
    const std::uint32_t rest = mask & ~(std::uint32_t{1} << last);
    int previous = -1;
    for (int p = 0; p < n && rest; ++p)
      if ((rest >> p & 1) && best[static_cast<std::size_t>(rest) * n + p] != kUnreachedSteps &&
          best[static_cast<std::size_t>(rest) * n + p] + d[p + 1][last + 1] == here && allowed(rest, last)) {
        previous = p;
        break;
      }
    mask = rest;
    last = previous;
  }
  route.length = best_last < 0 ? 0 : best_length;
  return route;
}

}  // namespace farlab
