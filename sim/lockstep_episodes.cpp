#include "sim/lockstep_episodes.h"

#include <stdexcept>
#include <utility>

namespace farlab {

LockstepEpisodes::LockstepEpisodes(int size, Worlds worlds)
    : worlds_(std::move(worlds)), slots_(static_cast<std::size_t>(size)) {
  for (Slot& slot : slots_) begin(slot);
}

void LockstepEpisodes::begin(Slot& slot) {
  slot.episode = started_++;
  slot.world = worlds_(slot.episode);
  slot.state = start_episode(*slot.world);
}

void LockstepEpisodes::restart() {
  for (Slot& slot : slots_) {
    begin(slot);
    slot.last = StepResult{};
  }
}

void LockstepEpisodes::step(std::span<const Action> actions) {
  if (actions.size() != slots_.size()) throw std::invalid_argument("LockstepEpisodes::step: one action per slot");
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& slot = slots_[i];
    slot.last = farlab::step(*slot.world, slot.state, actions[i]);
    if (!slot.last.done()) continue;
    // Kept, not copied: the ended episode's state and world move aside for the next episode's.
    std::swap(slot.ended_state, slot.state);
    slot.ended_world = std::move(slot.world);
    begin(slot);
  }
}

}  // namespace farlab
