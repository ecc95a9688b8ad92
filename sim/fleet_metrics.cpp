#include "sim/fleet_metrics.h"

#include <algorithm>

namespace farlab {

void FleetMetricsTracker::record(const FleetState& after, const FleetStepResult& result) {
  for (int u = 0; u < after.size(); ++u) {
    if (!result.took_step(u)) continue;
    const StepResult& r = result.uavs[u];
    reward_ += r.reward;
    parts_.add(r);
    if (r.event == StepEvent::Visit) {
      const int risk = static_cast<int>(r.risk);
      rescue_step_sum_[risk] += after.steps();
      ++rescue_count_[risk];
    }
  }
}

FleetMetrics FleetMetricsTracker::metrics(const FleetState& s) const {
  FleetMetrics out;
  out.size = s.size();
  Metrics& m = out.fleet;
  const EpisodeState& shared = s.shared();
  const int pois = field_->poi_count();
  const double ce = field_->params().CE;
  int uav_steps = 0;
  double energy = 0;
  for (int u = 0; u < s.size(); ++u) {
    const UavState& uav = s.uav(u);
    UavMetrics& um = out.uavs[u];
    um.steps = uav.steps;
    um.collisions = uav.collisions;
    um.visited = uav.visited_count;
    um.energy = std::max(0.0, uav.battery) / ce;
    um.returned = uav.end == EpisodeEnd::Landed;
    um.reward = uav.reward;
    uav_steps += uav.steps;
    m.collisions += uav.collisions;
    energy += um.energy;
    out.landed += um.returned;
  }
  m.coverage = pois == 0 ? 1.0 : static_cast<double>(shared.visited.size()) / pois;
  m.safety = uav_steps == 0 ? 1.0 : static_cast<double>(uav_steps - m.collisions) / uav_steps;  // Eq. 8
  m.energy = energy / s.size();
  m.steps = s.steps();
  m.returned = out.landed == s.size();
  m.reward = reward_;
  m.reward_parts = parts_;
  m.lost = shared.lost_count;
  m.visited = rescue_count_;
  for (int k = 0; k < kRiskCount; ++k)
    if (rescue_count_[k] > 0) m.rescue_step[k] = static_cast<double>(rescue_step_sum_[k]) / rescue_count_[k];
  return out;
}

}  // namespace farlab
