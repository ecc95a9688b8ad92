#include "sim/episode_record.h"

namespace farlab {

EpisodeRecorder::EpisodeRecorder(const Field& field) : field_(&field), state_(start_episode(field)), tracker_(field) {
  record_.rescue_step.assign(field.poi_count(), -1);
  record_.states.push_back(state_);
  record_.metrics_after.push_back(tracker_.metrics(state_));
  record_.cells.push_back(field.cell(state_.cell));
}

const StepResult& EpisodeRecorder::record(Action action) {
  const StepResult r = step(*field_, state_, action);
  tracker_.record(state_, r);
  if (r.event == StepEvent::Visit) record_.rescue_step[r.poi] = state_.steps;
  record_.actions.push_back(action);
  record_.results.push_back(r);
  record_.states.push_back(state_);
  record_.metrics_after.push_back(tracker_.metrics(state_));
  record_.cells.push_back(field_->cell(state_.cell));
  return record_.results.back();
}

EpisodeRecord EpisodeRecorder::finish() {
  record_.final_state = record_.states.back();
  record_.metrics = record_.metrics_after.back();
  return std::move(record_);
}

EpisodeRecord replay(const Field& field, std::span<const Action> actions) {
  EpisodeRecorder recorder(field);
  for (Action a : actions) {
    if (recorder.done()) break;
    recorder.record(a);
  }
  return recorder.finish();
}

EpisodeRecord fly(const Field& field, const std::function<Action(const EpisodeState&)>& act) {
  EpisodeRecorder recorder(field);
  while (!recorder.done()) recorder.record(act(recorder.state()));
  return recorder.finish();
}

}  // namespace farlab
