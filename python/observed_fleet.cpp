#include "python/observed_fleet.h"

namespace farlab::python {

void observe_fleet(const Field& field, const FleetState& fleet, std::span<const float> start, std::span<float> obs) {
  for (int u = 0; u < fleet.size(); ++u)
    observe(field, fleet.view(u), start, obs.subspan(start.size() * static_cast<std::size_t>(u), start.size()));
}

bool fleet_truncated(const FleetState& fleet) {
  for (int u = 0; u < fleet.size(); ++u)
    if (fleet.uav(u).end == EpisodeEnd::StepCap) return true;
  return false;
}

bool fleet_terminated(const FleetState& fleet) { return fleet.done() && !fleet_truncated(fleet); }

ObservedFleet::ObservedFleet(const Field& field)
    : state_(field), log_(field), start_(static_cast<std::size_t>(observation_floats(field))) {
  write_planes(field, start_episode(field), start_);
}

void ObservedFleet::reset(const Field& field, std::span<float> obs) {
  state_ = FleetState(field);
  log_.restart(field);
  write_planes(field, start_episode(field), start_);
  observe_fleet(field, state_, start_, obs);
}

FleetStepResult ObservedFleet::step(const Field& field, const JointAction& actions, std::span<float> obs) {
  const FleetStepResult r = farlab::step(field, state_, actions);
  log_.record(actions, state_, r);
  observe_fleet(field, state_, start_, obs);
  return r;
}

}  // namespace farlab::python
