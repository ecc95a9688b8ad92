#include "sim/metrics.h"

namespace farlab {

void MetricsTracker::record(const EpisodeState& after, const StepResult& r) {
  reward_ += r.reward;
  parts_.add(r);
  if (r.event == StepEvent::Visit) {
    const int risk = static_cast<int>(r.risk);
    rescue_step_sum_[risk] += after.steps;
    ++rescue_count_[risk];
  }
}

Metrics MetricsTracker::metrics(const EpisodeState& s) const {
  Metrics m;
  const int pois = field_->poi_count();
  m.coverage = pois == 0 ? 1.0 : static_cast<double>(s.visited_count) / pois;
  m.safety = s.steps == 0 ? 1.0 : static_cast<double>(s.steps - s.collisions) / s.steps;  // Eq. 8
  m.energy = std::max(0.0, s.battery) / field_->params().CE;
  m.steps = s.steps;
  m.collisions = s.collisions;
  m.returned = s.end == EpisodeEnd::Landed;
  m.reward = reward_;
  m.reward_parts = parts_;
  m.lost = s.lost_count;
  m.visited = rescue_count_;
  for (int k = 0; k < kRiskCount; ++k)
    if (rescue_count_[k] > 0) m.rescue_step[k] = static_cast<double>(rescue_step_sum_[k]) / rescue_count_[k];
  return m;
}

}  // namespace farlab
