#include "planners/front/objective_point.h"

#include <algorithm>

namespace farlab {

namespace {

// -1, 0 or 1 as `a` is worse, as good as or better than `b` on each objective.
int compare_coverage(const ObjectivePoint& a, const ObjectivePoint& b) {
  return (a.visited > b.visited) - (a.visited < b.visited);
}

int compare_energy(const ObjectivePoint& a, const ObjectivePoint& b) {
  const double d = a.battery_left - b.battery_left;
  return (d > kEmptyBattery) - (d < -kEmptyBattery);
}

// Smaller hr_first is better, none the worst; fractions compared by cross-multiplying.
int compare_hr_first(const ObjectivePoint& a, const ObjectivePoint& b) {
  if (a.hr_visited == 0 || b.hr_visited == 0) return (a.hr_visited > 0) - (b.hr_visited > 0);
  const long lhs = a.hr_step_sum * b.hr_visited, rhs = b.hr_step_sum * a.hr_visited;
  return (lhs < rhs) - (lhs > rhs);
}

}  // namespace

ObjectivePoint objective_point(const EpisodeRecord& record) {
  ObjectivePoint p;
  const EpisodeState& end = record.final_state;
  p.visited = end.visited_count;
  p.steps = record.steps();
  p.coverage = record.metrics.coverage;
  p.energy = record.metrics.energy;
  p.battery_left = std::max(0.0, end.battery);
  p.returned = record.metrics.returned;
  for (int k = 0; k < record.steps(); ++k) {
    const StepResult& r = record.results[k];
    if (r.event == StepEvent::Visit && r.risk == Risk::High) {
      p.hr_step_sum += k + 1;
      ++p.hr_visited;
    }
  }
  return p;
}

bool dominates(const ObjectivePoint& a, const ObjectivePoint& b) {
  const int c = compare_coverage(a, b), e = compare_energy(a, b), h = compare_hr_first(a, b);
  return c >= 0 && e >= 0 && h >= 0 && (c > 0 || e > 0 || h > 0);
}

bool same_objectives(const ObjectivePoint& a, const ObjectivePoint& b) {
  return compare_coverage(a, b) == 0 && compare_energy(a, b) == 0 && compare_hr_first(a, b) == 0;
}

}  // namespace farlab
