#include "sim/fleet_record.h"

namespace farlab {

FleetRecorder::FleetRecorder(const Field& field) : field_(&field), state_(field), tracker_(field) {
  record_.rescue_step.assign(field.poi_count(), -1);
  record_.rescuer.assign(field.poi_count(), -1);
  record_.states.push_back(state_);
  record_.metrics_after.push_back(tracker_.metrics(state_));
}

const FleetStepResult& FleetRecorder::record(const JointAction& actions) {
  const FleetStepResult r = step(*field_, state_, actions);
  tracker_.record(state_, r);
  for (int u = 0; u < state_.size(); ++u)
    if (r.took_step(u) && r.uavs[u].event == StepEvent::Visit) {
      record_.rescue_step[r.uavs[u].poi] = state_.steps();
      record_.rescuer[r.uavs[u].poi] = u;
    }
  record_.actions.push_back(actions);
  record_.results.push_back(r);
  record_.states.push_back(state_);
  record_.metrics_after.push_back(tracker_.metrics(state_));
  return record_.results.back();
}

FleetRecord FleetRecorder::finish() {
  record_.metrics = record_.metrics_after.back();
  return std::move(record_);
}

FleetRecord replay_fleet(const Field& field, std::span<const JointAction> actions) {
  FleetRecorder recorder(field);
  for (const JointAction& a : actions) {
    if (recorder.done()) break;
    recorder.record(a);
  }
  return recorder.finish();
}

FleetRecord fly_fleet(const Field& field, const std::function<JointAction(const FleetState&)>& act) {
  FleetRecorder recorder(field);
  while (!recorder.done()) recorder.record(act(recorder.state()));
  return recorder.finish();
}

}  // namespace farlab
