#pragma once

#include <memory>

#include "app/background_job.h"
#include "sim/episode.h"
#include "sim/field.h"
#include "sim/fire_chances.h"
#include "sim/forecast.h"

namespace farlab::app {

// The player's forecast overlay (SPEC section 11): the chances of fire some ticks after the state
// on screen. 1000 members over 30 ticks take a few milliseconds on a 12 x 12 field, but the
// members, the ticks and the field are the user's to raise, so a thread of its own computes
// them (BackgroundJob) and a frame never waits; the last answer stays shown until a newer one
// comes.
class ForecastView {
 public:
  ForecastView();

  // Asks for the forecast from `state` on `field` (a dynamic one); nothing new when that is the
  // ask before. Asks made while the worker is busy replace each other.
  void request(std::shared_ptr<const Field> field, const EpisodeState& state, const ForecastRequest& request) {
    job_.request({std::move(field), state, request});
  }
  // Takes the worker's answer into shown(), if it is newer than that; true when it was.
  bool update() { return job_.update(); }
  // Forgets the asks and the answer shown: the field changed, or the overlay went off.
  void clear() { job_.clear(); }

  // The chances of the newest ask answered since the last clear(); null before any.
  const FireChances* shown() const { return job_.shown(); }
  // The field and state they were forecast from (where the PoIs stood). Precondition: shown().
  const Field& shown_field() const { return *job_.shown_ask().field; }
  const EpisodeState& shown_state() const { return job_.shown_ask().state; }
  // Whether the newest ask's answer is still to come: the window keeps drawing until it is.
  bool pending() const { return job_.pending(); }
  // The wall time the shown answer took to compute.
  double seconds() const { return job_.seconds(); }
  // Blocks until the worker has answered the newest ask (update() still takes the answer).
  void wait() { job_.wait(); }

 private:
  struct Ask {
    std::shared_ptr<const Field> field;
    EpisodeState state;
    ForecastRequest request;
    bool operator==(const Ask& o) const {
      return field == o.field && state == o.state && request.members == o.request.members &&
             request.ticks == o.request.ticks && request.seed == o.request.seed;
    }
  };
  BackgroundJob<Ask, FireChances> job_;
};

}  // namespace farlab::app
