#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/comparison.h"
#include "app/episode_player.h"
#include "app/record_curves.h"
#include "app/training_session.h"
#include "planners/registry.h"
#include "sim/episode.h"
#include "sim/field.h"

namespace farlab::app {

// Loads a flight into the player at its end: the whole flight first, Home replays it from the take-off.
void show_flight(EpisodePlayer& player, std::shared_ptr<const Field> field, FlownEpisode episode, std::string source);

// What TrainingController::update() found in the session's snapshot.
struct TrainingNews {
  std::string message;  // for the status line; empty: nothing to say
  bool error = false;
  bool curves_grew = false;
  bool ended = false;  // a training of the field ended this frame: its result is in the comparison
};

// The window's training: the session, the queue of "compare all", the comparison of the field's
// results, and each frame's snapshot turned into curves, the player's flight and news.
class TrainingController {
 public:
  explicit TrainingController(const PlannerRegistry& registry);

  // Starts training on `field`; the reason it cannot (a null field, a bad request), or none.
  std::optional<std::string> start(std::shared_ptr<const Field> field, const TrainingRequest& request);
  // Queues every planner of the registry (its default preset, `seed`, at most `seconds` each) and
  // starts the first; the reason none could start, or none.
  std::optional<std::string> start_all(std::shared_ptr<const Field> field, std::uint64_t seed, double seconds);
  void pause() { session_.pause(); }
  void resume() { session_.resume(); }
  // Training goes on with the edited `field` (TrainingSession::continue_on); update() says what it carried over.
  void continue_on(std::shared_ptr<const Field> field) { session_.continue_on(std::move(field)); }
  // Stops the training (keeping what it learned) and forgets the queue.
  void stop();

  // Takes the session's snapshot (call once a frame, for the document's current `field`): the
  // curves grow, the player follows the newest greedy flight (unless the user drives it), a
  // training of this field that ended is measured, shown and added to the comparison, and the
  // queue moves on.
  TrainingNews update(const std::shared_ptr<const Field>& field, EpisodePlayer& player);
  // The document's field changed: its comparison and queue go.
  void field_changed();
  // Whether the player follows the live greedy flight: false once the user steps through one,
  // true again when training starts.
  void follow_live(bool follow) { follow_live_ = follow; }

  // TrainingSession::request_inspection, and its answer from the last update (taken once).
  void request_inspection(const EpisodeState& at) { session_.request_inspection(at); }
  std::optional<std::pair<EpisodeState, CellOverlay>> take_inspection() { return std::exchange(inspection_, {}); }

  TrainingState state() const { return session_.state(); }
  bool running() const;
  // The planner was trained (or trains) on `field`.
  bool trained_on(const std::shared_ptr<const Field>& field) const;
  // A planner of `field` to save: its training ended, stopped or is paused.
  bool has_planner_to_save(const std::shared_ptr<const Field>& field) const;
  // The planner file (planners/planner_file.h) of that planner. Throws std::logic_error without one.
  std::string planner_file_text();
  // The last snapshot's progress (its records are in curves()).
  const TrainingSnapshot& snapshot() const { return snapshot_; }
  const TrainingRequest& request() const { return session_.request(); }
  const RecordCurves& curves() const { return curves_; }
  const Comparison& comparison() const { return comparison_; }
  void clear_comparison() { comparison_.clear(); }
  std::size_t queued() const { return queue_.size(); }

 private:
  std::optional<std::string> start_next_queued(const std::shared_ptr<const Field>& field);

  const PlannerRegistry* registry_;
  TrainingSession session_;
  RunQueue queue_;
  Comparison comparison_;
  RecordCurves curves_;
  TrainingSnapshot snapshot_;
  bool reported_ = true;  // the ended session's result is in the comparison
  bool follow_live_ = true;
  std::optional<std::pair<EpisodeState, CellOverlay>> inspection_;
};

}  // namespace farlab::app
