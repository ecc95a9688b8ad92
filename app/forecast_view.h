#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>

#include "sim/episode.h"
#include "sim/field.h"
#include "sim/fire_chances.h"
#include "sim/forecast.h"

namespace farlab::app {

// The player's forecast overlay (SPEC section 11): the chances of fire some ticks after the state
// on screen. 1000 members over 30 ticks take a few milliseconds on a 12 x 12 field, but the
// members, the ticks and the field are the user's to raise, so a thread of its own computes
// them and a frame never waits; as with OverlayCache, the last answer stays shown until a
// newer one comes.
class ForecastView {
 public:
  ForecastView();
  ForecastView(const ForecastView&) = delete;
  ForecastView& operator=(const ForecastView&) = delete;

  // Asks for the forecast from `state` on `field` (a dynamic one); nothing new when that is the
  // ask before. The worker takes the newest ask once it is free: asks in between are dropped,
  // so scrubbing costs one forecast at a time.
  void request(std::shared_ptr<const Field> field, const EpisodeState& state, const ForecastRequest& request);
  // Takes the worker's answer into shown(), if it is newer than that; true when it was.
  bool update();
  // Forgets the asks and the answer shown: the field changed, or the overlay went off.
  void clear();

  // The chances of the newest ask answered since the last clear(); null before any.
  const FireChances* shown() const { return shown_ ? &*shown_ : nullptr; }
  // The field and state they were forecast from (where the PoIs stood). Precondition: shown().
  const Field& shown_field() const { return *shown_from_.field; }
  const EpisodeState& shown_state() const { return shown_from_.state; }
  // Whether the newest ask's answer is still to come: the window keeps drawing until it is.
  bool pending() const { return asked_ > shown_ask_; }
  // The wall time the shown answer took to compute.
  double seconds() const { return seconds_; }
  // Blocks until the worker has answered the newest ask (update() still takes the answer).
  void wait();

 private:
  struct Ask {
    std::shared_ptr<const Field> field;
    EpisodeState state;
    ForecastRequest request;
    std::uint64_t number = 0;  // counts asks since construction
  };
  struct Answer {
    Ask ask;
    std::optional<FireChances> chances;  // none: the forecast could not be made
    double seconds = 0;
  };
  void work(std::stop_token stop);

  std::optional<Ask> last_;      // the newest ask, to tell a repeat (UI thread)
  std::uint64_t asked_ = 0;      // its number
  std::uint64_t shown_ask_ = 0;  // the number of the ask shown_ answers, or of the last clear()
  std::optional<FireChances> shown_;
  Ask shown_from_;
  double seconds_ = 0;

  std::mutex mutex_;
  std::condition_variable_any changed_;
  std::optional<Ask> job_;        // an ask the worker has not taken yet
  std::optional<Answer> answer_;  // the worker's newest answer, not yet taken
  std::uint64_t answered_ = 0;    // the number of the newest ask the worker has answered
  std::jthread worker_;           // last: it starts once the rest is made, and stops first
};

}  // namespace farlab::app
