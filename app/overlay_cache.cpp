#include "app/overlay_cache.h"

namespace farlab::app {

std::optional<EpisodeState> OverlayCache::request(const EpisodeState& at, bool live, Clock::time_point now) {
  if (asked_ == at && !(live && now - asked_time_ >= kRefresh)) return std::nullopt;
  asked_ = at;
  asked_time_ = now;
  return at;
}

void OverlayCache::receive(std::pair<EpisodeState, CellOverlay> answer) {
  if (answer.first == asked_) shown_ = std::move(answer.second);
}

void OverlayCache::clear() {
  asked_.reset();
  shown_.reset();
}

}  // namespace farlab::app
