#pragma once

#include <functional>
#include <span>
#include <vector>

#include "sim/metrics.h"

namespace farlab {

// One episode as a value, recorded once (ARCHITECTURE.md "One episode, recorded once"): the
// state, the step result and the metrics after every step, produced by flying a planner or
// replaying a file. The states carry the fire's tick and the PoIs, so on a dynamic field the
// world at step k is Field + states[k] (sim/world.h). The player, the renderer, the trajectory
// writer and evaluate all take it; none flies the episode again.
struct EpisodeRecord {
  std::vector<Action> actions;         // flown, one per step
  std::vector<EpisodeState> states;    // the start, then after every step: steps() + 1
  std::vector<StepResult> results;     // one per step
  std::vector<Metrics> metrics_after;  // the metrics of the first k steps, k = 0..steps()
  std::vector<Cell> cells;             // the UAV's cell in each state
  std::vector<int> rescue_step;        // per PoI: the step it was visited at, or -1
  // The steps (from 1, in order) whose action a planner's way-home shield chose over its
  // policy's (SPEC section 11); empty for a replay, which has no policy.
  std::vector<int> shielded;
  EpisodeState final_state;  // states.back()
  Metrics metrics;           // metrics_after.back(): of the whole episode

  int steps() const { return static_cast<int>(results.size()); }
  // Steps taken; fewer than the actions given when the episode ended early.
  std::size_t steps_taken() const { return results.size(); }
  friend bool operator==(const EpisodeRecord&, const EpisodeRecord&) = default;
};

// Records an episode step by step from the start.
class EpisodeRecorder {
 public:
  explicit EpisodeRecorder(const Field& field);
  const EpisodeState& state() const { return state_; }
  bool done() const { return state_.done(); }
  // Takes one step and records it. Precondition: !done().
  const StepResult& record(Action action);
  // The record so far; the recorder is left empty.
  EpisodeRecord finish();

 private:
  const Field* field_;
  EpisodeState state_;
  MetricsTracker tracker_;
  EpisodeRecord record_;
};

// Replays actions from the start of an episode, stopping where the episode ends.
EpisodeRecord replay(const Field& field, std::span<const Action> actions);
// Flies the actions `act` chooses from the start until the episode ends (the battery bounds it).
EpisodeRecord fly(const Field& field, const std::function<Action(const EpisodeState&)>& act);

}  // namespace farlab
