#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "app/flown_episode.h"
#include "planners/planner.h"
#include "planners/registry.h"
#include "sim/episode.h"
#include "sim/field.h"

namespace farlab::app {

enum class TrainingState { Idle, Training, Paused, Finished, Stopped, Failed };
// "idle", "training", "paused", "finished", "stopped", "failed".
std::string_view to_string(TrainingState state);

// What to train: a planner of the registry, its preset, parameter changes, seed and budget.
struct TrainingRequest {
  std::string planner;                                          // registry name
  std::string preset;                                           // empty: the planner's default
  std::vector<std::pair<std::string, std::string>> parameters;  // name, value text: set after the preset
  std::uint64_t seed = 1;
  TrainingBudget budget;  // episodes 0: the planner's own default; seconds 0: no limit
};

// Training went on with an edited field (TrainingSession::continue_on).
struct FieldChange {
  int episode = 0;      // episodes trained before it
  std::string carried;  // "carried over", or "started afresh: <why>"
};

// What the UI thread takes from the training thread each frame, under a short lock.
struct TrainingSnapshot {
  TrainingState state = TrainingState::Idle;
  std::shared_ptr<const Field> field;       // the field trained on: the greedy flight and inspection are of it
  std::vector<TrainingRecord> new_records;  // records finished since the previous take_snapshot()
  std::vector<std::string> extra_columns;   // the planner's Planner::extra_columns()
  int episode = 0;
  int total_episodes = 0;               // from TrainingProgress (the budget the planner works to)
  double seconds = 0;                   // training wall time so far, pauses excluded
  double episodes_per_second = 0;       // recent rate
  std::optional<FlownEpisode> greedy;   // set only when a greedy flight newer than the one last taken exists
  std::string error;                    // what() of an exception thrown by the planner (state Failed)
  // The answer to the newest request_inspection() not yet handed over, with the state it inspected.
  std::optional<std::pair<EpisodeState, CellOverlay>> inspection;
  std::optional<FieldChange> field_change;  // the newest since the previous take_snapshot()
};

// Trains one planner at a time on its own thread for the window (MuJoCo simulate's split): the
// training thread publishes at each episode boundary, where it also pauses and answers what the
// UI asked of the planner (its pending requests); the UI thread only swaps data under a short
// lock and never waits for an episode to end.
class TrainingSession {
 public:
  // How often, at most, the greedy trajectory is flown again during training.
  static constexpr std::chrono::milliseconds kGreedyInterval{250};

  explicit TrainingSession(const PlannerRegistry& registry);
  ~TrainingSession();  // requests stop and joins
  TrainingSession(const TrainingSession&) = delete;
  TrainingSession& operator=(const TrainingSession&) = delete;

  // Discards any earlier planner (stopping its thread) and starts training a new one on `field` on its own thread.
  // Throws std::invalid_argument, before any thread starts and leaving the session as it was, for a null field or
  // an unknown planner, preset, parameter name or bad value (the message names it).
  void start(std::shared_ptr<const Field> field, const TrainingRequest& request);
  void pause();  // takes effect at the next episode boundary: state() says Paused from then on
  void resume();
  // Ends training at the planner's next stop check, keeping what was learned: state Stopped (Finished if the budget
  // ran out first). Does not wait.
  void stop();
  TrainingState state() const;
  TrainingSnapshot take_snapshot();
  // Asks for the planner's inspection of `at`, published in a later snapshot: by the training thread at its next
  // episode boundary (paused: at once), else by the next take_snapshot(). Never waits; a newer request replaces one
  // not yet answered. Ignored when there is no planner.
  void request_inspection(const EpisodeState& at);
  // Runs fn on the planner on this thread when training is not changing it (paused, finished, stopped, failed) and
  // returns true; returns false (fn not run) while it trains or when there is no planner. Never waits.
  bool with_planner(const std::function<void(const Planner&)>& fn);
  // Asks training to go on with `field` (the field edited) at its next episode boundary, on the training thread: a
  // planner of the same kind, values and seed for it, loaded with what the old one saved when that fits (else
  // fresh), trains for what is left of the budget. Never waits; a newer request replaces one not yet taken.
  // Ignored unless training or paused.
  void continue_on(std::shared_ptr<const Field> field);
  std::shared_ptr<const Field> field() const;  // the field being trained on (null before start)
  // The request started, its preset resolved to the planner's default when it was empty.
  const TrainingRequest& request() const;
  double wall_seconds() const;  // training time so far, pauses excluded

 private:
  using Clock = std::chrono::steady_clock;

  // Training time, pauses excluded; guarded by mutex_.
  struct Stopwatch {
    Clock::duration total{};
    std::optional<Clock::time_point> since;  // running since then
    void run() { since = since.value_or(Clock::now()); }
    void halt();
    double seconds() const;
  };

  void discard();
  void train(std::stop_token stop, TrainingBudget budget);
  void on_episode(const TrainingProgress& progress, const std::stop_token& stop, std::stop_source& planner_stop);
  // Waits at an episode boundary while paused or while the planner is lent out, answering inspections; a field to go
  // on with ends a pause's wait, not a loan's. Holds the lock on entry and on return.
  void park(std::unique_lock<std::mutex>& lock, const std::stop_token& stop);
  // After the planner's train() returned: switches to each field asked for (continue_on) and sets the budget left;
  // false when training ends instead.
  bool go_on_edited(const std::stop_token& stop, TrainingBudget& budget);
  // Replaces the planner by one of the same kind for `field`, carrying over what fits.
  void switch_to(std::shared_ptr<const Field> field);
  // Answers the pending inspection request, if any, outside the lock (held on entry and on return).
  void answer_inspection(std::unique_lock<std::mutex>& lock);

  const PlannerRegistry* registry_;
  TrainingRequest request_;
  // Changed by the training thread under mutex_ when it goes on with an edited field.
  std::shared_ptr<const Field> field_;
  std::unique_ptr<Planner> planner_;

  // Touched only by the training thread.
  Clock::time_point last_greedy_{};
  int rate_episode_ = 0;
  double rate_seconds_ = 0;
  // Added to the planner's episode numbers: the episodes of the planners before it (field edits), less those it
  // counts itself (a network planner loaded goes on counting from the episodes saved).
  int episode_offset_ = 0;
  std::optional<int> episodes_before_;  // set by a switch until the new planner's first episode fixes the offset

  mutable std::mutex mutex_;
  std::condition_variable changed_;  // any of the below changed
  TrainingState state_ = TrainingState::Idle;
  bool running_ = false;          // the training thread may be changing the planner
  bool parked_ = false;           // the training thread waits at an episode boundary
  bool pause_requested_ = false;  // park at the next boundary until resume() or stop()
  int borrowers_ = 0;             // with_planner calls using the planner (parked or ended only)
  std::vector<TrainingRecord> pending_;
  std::vector<std::string> extra_columns_;
  int episode_ = 0;
  int total_episodes_ = 0;
  double episodes_per_second_ = 0;
  Stopwatch watch_;
  std::optional<FlownEpisode> greedy_;
  std::string error_;
  std::optional<EpisodeState> inspect_at_;  // asked, not yet answered
  std::optional<std::pair<EpisodeState, CellOverlay>> inspection_;
  std::shared_ptr<const Field> next_field_;  // asked by continue_on, not yet taken
  std::optional<FieldChange> field_change_;

  std::jthread thread_;  // last: joined before everything it uses is destroyed
};

}  // namespace farlab::app
