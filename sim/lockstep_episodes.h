#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "sim/episode.h"
#include "sim/present.h"

namespace farlab {

// Episodes of one field flown in lockstep, a synchronous vector environment (as EnvPool's and
// Gymnasium's are): one step() moves the episode in every slot by that slot's action. For those
// who fly many episodes at once: A2C's rollouts, Python's VectorEnv. It takes actions, not
// policies: what chooses them is the caller's.
//
// Episodes are numbered from 0 as they start: slots 0..size-1 first, then, within a step, the
// slots whose episode ended, in slot order. Episode k flies the world `worlds(k)` gives: the
// field itself, or a realisation of its spreading fire of the caller's choosing. An episode that
// ends is replaced in the same step by the next, on the base with a full battery at tick 0 (SPEC
// section 2): every slot's episode is running between steps, and the one that ended stays
// readable (ended_present) until the next step.
//
// A joint action (SPEC section 10) fits this shape: with K UAVs per episode `actions` would hold K
// per slot, slot-major, and step() hand each slot's K to the joint step.
class LockstepEpisodes {
 public:
  using Worlds = std::function<std::shared_ptr<const Field>(std::uint64_t episode)>;

  // Starts episodes 0..size-1.
  LockstepEpisodes(int size, Worlds worlds);

  // Replaces every slot's episode with a new one, numbered on from those started so far.
  void restart();
  // Flies one step of every slot's episode, slot i by actions[i] (size() of them).
  void step(std::span<const Action> actions);

  int size() const { return static_cast<int>(slots_.size()); }
  // Episodes started so far.
  std::uint64_t started() const { return started_; }

  // The running episode in `slot`: its number, its world and its present.
  std::uint64_t episode(int slot) const { return at(slot).episode; }
  const Field& world(int slot) const { return *at(slot).world; }
  const EpisodeState& state(int slot) const { return at(slot).state; }
  Present present(int slot) const { return {world(slot), state(slot)}; }
  // What the slot's last step did; not done before the first step of a new start.
  const StepResult& last(int slot) const { return at(slot).last; }
  // When last(slot).done(): the episode that ended on it, as it ended.
  Present ended_present(int slot) const { return {*at(slot).ended_world, at(slot).ended_state}; }

 private:
  struct Slot {
    std::uint64_t episode = 0;
    std::shared_ptr<const Field> world;
    EpisodeState state;
    StepResult last;
    std::shared_ptr<const Field> ended_world;
    EpisodeState ended_state;
  };

  const Slot& at(int slot) const { return slots_[static_cast<std::size_t>(slot)]; }
  // Puts the next episode into `slot`.
  void begin(Slot& slot);

  Worlds worlds_;
  std::vector<Slot> slots_;
  std::uint64_t started_ = 0;
};

}  // namespace farlab
