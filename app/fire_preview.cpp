#include "app/fire_preview.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/fire_timeline.h"

namespace farlab::app {

void FirePreview::show(std::shared_ptr<const Field> field) {
  if (field == field_) return;
  const int tick = state_.tick;
  field_ = field && field->dynamic() ? std::move(field) : nullptr;
  state_ = {};
  last_tick_ = 0;
  if (!field_) return;
  const int runs = field_->flee() ? field_->width() + field_->height() : 0;
  const double bound = std::floor(fire_tick_bound(field_->scenario()));
  last_tick_ = static_cast<int>(std::min<double>(field_->fire().last_tick() + runs, bound));
  state_ = start_episode(*field_);
  seek(tick);
}

void FirePreview::seek(int tick) {
  if (!field_) return;
  tick = std::clamp(tick, 0, last_tick_);
  if (tick < state_.tick) state_ = start_episode(*field_);
  while (state_.tick < tick) fire_tick(*field_, state_);
}

}  // namespace farlab::app
