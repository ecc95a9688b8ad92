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

// What the UI thread takes from the training thread each frame, under a short lock.
struct TrainingSnapshot {
  TrainingState state = TrainingState::Idle;
  std::vector<TrainingRecord> new_records;  // records finished since the previous take_snapshot()
  std::vector<std::string> extra_columns;   // the planner's Planner::extra_columns()
  int episode = 0;
  int total_episodes = 0;               // from TrainingProgress (the budget the planner works to)
  double seconds = 0;                   // training wall time so far, pauses excluded
  double episodes_per_second = 0;       // recent rate
  std::optional<EpisodeRecord> greedy;  // set only when a greedy trajectory newer than the one last taken exists
  std::string error;                    // what() of an exception thrown by the planner (state Failed)
  // The answer to the newest request_inspection() not yet handed over, with the state it inspected.
  std::optional<std::pair<EpisodeState, CellOverlay>> inspection;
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
  void on_episode(const TrainingProgress& progress, const std::stop_token& stop);
  // Answers the pending inspection request, if any, outside the lock (held on entry and on return).
  void answer_inspection(std::unique_lock<std::mutex>& lock);

  const PlannerRegistry* registry_;
  std::shared_ptr<const Field> field_;
  TrainingRequest request_;
  std::unique_ptr<Planner> planner_;

  // Touched only by the training thread.
  Clock::time_point last_greedy_{};
  int rate_episode_ = 0;
  double rate_seconds_ = 0;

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
  std::optional<EpisodeRecord> greedy_;
  std::string error_;
  std::optional<EpisodeState> inspect_at_;  // asked, not yet answered
  std::optional<std::pair<EpisodeState, CellOverlay>> inspection_;

  std::jthread thread_;  // last: joined before everything it uses is destroyed
};

}  // namespace farlab::app
