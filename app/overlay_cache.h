#pragma once

#include <chrono>
#include <optional>
#include <utility>

#include "planners/planner.h"
#include "sim/episode.h"

namespace farlab::app {

// The field view's overlay: the trained planner's inspection of the state the player shows. It
// is asked of the training session, which answers when it can (TrainingSession::request_inspection),
// so the window never waits for it; the last answer stays shown until a newer one comes.
class OverlayCache {
 public:
  using Clock = std::chrono::steady_clock;
  // While the planner learns, the overlay of an unchanged state is asked again this often: more
  // would slow a fast learner for a picture no one can read that quickly.
  static constexpr std::chrono::milliseconds kRefresh{400};

  // What to ask the planner now, if anything: `at` when it is not the state last asked, or, while
  // the planner learns (`live`), when that was asked kRefresh ago or more.
  std::optional<EpisodeState> request(const EpisodeState& at, bool live, Clock::time_point now);
  // An answer of the training session: kept when it is of the state last asked.
  void receive(std::pair<EpisodeState, CellOverlay> answer);
  // The planner changed (training ended, another began): ask again, still showing the last answer.
  void refresh() { asked_.reset(); }
  // Forgets everything: the overlay belonged to another field.
  void clear();
  // The newest answer kept; null before any.
  const CellOverlay* inspection() const { return shown_ ? &*shown_ : nullptr; }

 private:
  std::optional<EpisodeState> asked_;
  Clock::time_point asked_time_{};
  std::optional<CellOverlay> shown_;
};

}  // namespace farlab::app
