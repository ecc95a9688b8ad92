#pragma once

#include <optional>

#include "sim/episode_record.h"

namespace farlab {

// A flight as a point in the objective space of SPEC section 12: CR and EC to maximise, hr_first
// (the mean rescue step of the HR PoIs visited) to minimise. It keeps the counts the objectives
// come from, so that dominance is decided on integers wherever it can be: CR by the PoIs
// visited, hr_first as the exact fraction hr_step_sum / hr_visited.
struct ObjectivePoint {
  int visited = 0;  // PoIs visited: CR = visited / PoIs
  int steps = 0;    // flight steps, L included
  double coverage = 1;
  double energy = 1;        // EC as the sim reports it: max(0, En_T) / CE
  double battery_left = 0;  // max(0, En_T), in the battery's units
  long hr_step_sum = 0;     // the rescue steps of the HR PoIs visited, summed
  int hr_visited = 0;
  bool returned = false;

  // hr_first; none for a flight that visits no HR PoI, which is the worst on it.
  std::optional<double> hr_first() const {
    if (hr_visited == 0) return std::nullopt;
    return static_cast<double>(hr_step_sum) / hr_visited;
  }
};

// The point of a flown or replayed episode; a PoI counts as HR by its class at the visit.
ObjectivePoint objective_point(const EpisodeRecord& record);

// Whether `a` is at least as good as `b` on every objective and better on one. Energies within
// kEmptyBattery of each other count as equal: the battery is a float sum of the steps' energies,
// whose last bits depend on the order of the steps, not on the flight's worth.
bool dominates(const ObjectivePoint& a, const ObjectivePoint& b);
// Whether the two points are equal on every objective (in the sense of dominates).
bool same_objectives(const ObjectivePoint& a, const ObjectivePoint& b);

}  // namespace farlab
