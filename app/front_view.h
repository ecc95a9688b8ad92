#pragma once

#include <memory>
#include <optional>
#include <string>

#include "app/background_job.h"
#include "planners/front/field_front.h"
#include "sim/field.h"

namespace farlab::app {

// A field's exact front (SPEC section 12) as the Trade-offs window shows it, or why there is none.
struct FrontAnswer {
  std::optional<FieldFront> front;  // none: refused (a spreading fire, too many PoIs)
  std::string refusal;              // why there is no front
};

// The Trade-offs window's front. 16 PoIs take a few hundred milliseconds, more than a frame, so
// a thread of its own computes it (BackgroundJob) whenever the field changes, and the front of
// the field before stays shown until the new one is made.
class FrontView {
 public:
  FrontView();

  // Asks for the front of `field`; nothing new when it is the field asked before.
  void request(std::shared_ptr<const Field> field) { job_.request(std::move(field)); }
  // Takes the worker's answer into shown(), if it is newer than that; true when it was.
  bool update() { return job_.update(); }
  // The front of the newest field answered; null before any.
  const FrontAnswer* shown() const { return job_.shown(); }
  // The field it is the front of. Precondition: shown().
  const std::shared_ptr<const Field>& shown_field() const { return job_.shown_ask(); }
  bool pending() const { return job_.pending(); }
  // The wall time the shown front took.
  double seconds() const { return job_.seconds(); }
  // Blocks until the worker has answered the newest ask.
  void wait() { job_.wait(); }

 private:
  BackgroundJob<std::shared_ptr<const Field>, FrontAnswer> job_;
};

}  // namespace farlab::app
