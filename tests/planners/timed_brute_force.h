#pragma once

#include <unordered_set>
#include <vector>

#include "sim/episode.h"
#include "tests/planners/brute_force.h"

namespace farlab::testing {

// The best flight on a dynamic field without flee, by breadth-first search over the
// time-expanded state space: one layer per step, each state (cell, visited set) flown on with
// sim's step() for all five actions (hovering included), collisions never taken. The most PoIs
// visited in a flight that lands, then the fewest steps (landing included).
inline BruteForceBest timed_brute_force_best(const Field& field) {
  BruteForceBest best;
  std::vector<EpisodeState> layer = {start_episode(field)}, next;
  std::unordered_set<std::uint64_t> seen;
  while (!layer.empty()) {
    next.clear();
    seen.clear();
    for (const EpisodeState& s : layer)
      for (Action a : kAllActions) {
        EpisodeState after = s;
        if (step(field, after, a).event == StepEvent::Collision) continue;
        if (after.done()) {
          const bool better =
              after.visited_count > best.visited || (after.visited_count == best.visited && after.steps < best.steps);
          if (after.end == EpisodeEnd::Landed && better) best = {after.visited_count, after.steps};
          continue;
        }
        // Without flee the rest of a state follows from its cell, visited set and step.
        if (seen.insert(after.visited.words()[0] * static_cast<std::uint64_t>(field.cell_count()) + after.cell).second)
          next.push_back(after);
      }
    layer.swap(next);
  }
  return best;
}

}  // namespace farlab::testing
