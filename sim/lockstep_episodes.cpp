#include "sim/lockstep_episodes.h"

#include <stdexcept>
#include <utility>

namespace farlab {

template <class State>
Lockstep<State>::Lockstep(int size, Worlds worlds)
    : worlds_(std::move(worlds)), slots_(static_cast<std::size_t>(size)) {
  for (Slot& slot : slots_) begin(slot);
  if (!slots_.empty()) per_slot_ = Flight::actions(*slots_.front().world);
}

template <class State>
void Lockstep<State>::begin(Slot& slot) {
  slot.episode = started_++;
  slot.world = worlds_(slot.episode);
  slot.state = Flight::start(*slot.world);
}

template <class State>
void Lockstep<State>::restart() {
  for (Slot& slot : slots_) {
    begin(slot);
    slot.last = Result{};
    slot.ended = false;
  }
}

template <class State>
void Lockstep<State>::step(std::span<const Action> actions) {
  const auto k = static_cast<std::size_t>(per_slot_);
  if (actions.size() != slots_.size() * k)
    throw std::invalid_argument("Lockstep::step: actions_per_slot() actions per slot");
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& slot = slots_[i];
    slot.last = Flight::step(*slot.world, slot.state, actions.subspan(i * k, k));
    slot.ended = slot.state.done();
    if (!slot.ended) continue;
    // Kept, not copied: the ended episode's state and world move aside for the next episode's.
    std::swap(slot.ended_state, slot.state);
    slot.ended_world = std::move(slot.world);
    begin(slot);
  }
}

template class Lockstep<EpisodeState>;
template class Lockstep<FleetState>;

}  // namespace farlab
