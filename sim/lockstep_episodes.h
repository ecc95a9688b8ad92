#pragma once

#include <algorithm>
#include <concepts>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "sim/episode.h"
#include "sim/fleet.h"
#include "sim/present.h"

namespace farlab {

// What a slot of the lockstep stepper flies: a lone UAV's episode, one action per slot, or a
// fleet's (SPEC section 10), one action per UAV of the field's fleet.
template <class State>
struct LockstepFlight;

template <>
struct LockstepFlight<EpisodeState> {
  using Result = StepResult;
  static EpisodeState start(const Field& world) { return start_episode(world); }
  static int actions(const Field&) { return 1; }
  static StepResult step(const Field& world, EpisodeState& state, std::span<const Action> actions) {
    return farlab::step(world, state, actions[0]);
  }
};

template <>
struct LockstepFlight<FleetState> {
  using Result = FleetStepResult;
  static FleetState start(const Field& world) { return FleetState(world); }
  static int actions(const Field& world) { return world.fleet_size(); }
  static FleetStepResult step(const Field& world, FleetState& state, std::span<const Action> actions) {
    JointAction joint{};
    std::copy(actions.begin(), actions.end(), joint.begin());
    return farlab::step(world, state, joint);
  }
};

// Episodes of one field flown in lockstep, a synchronous vector environment (as EnvPool's and
// Gymnasium's are): one step() moves the episode in every slot by that slot's actions. For those
// who fly many episodes at once: A2C's rollouts, Python's VectorEnv. It takes actions, not
// policies: what chooses them is the caller's.
//
// Episodes are numbered from 0 as they start: slots 0..size-1 first, then, within a step, the
// slots whose episode ended, in slot order. Episode k flies the world `worlds(k)` gives: the
// field itself, or a realisation of its spreading fire of the caller's choosing. An episode that
// ends is replaced in the same step by the next, on the base with a full battery at tick 0 (SPEC
// section 2): every slot's episode is running between steps, and the one that ended stays
// readable (ended_state) until the next step.
//
// A fleet's episodes (State = FleetState) take the fleet's K actions per slot, slot-major, each
// slot's K a joint step's; a fleet's episode ends when no UAV flies.
template <class State>
class Lockstep {
 public:
  using Flight = LockstepFlight<State>;
  using Result = typename Flight::Result;
  using Worlds = std::function<std::shared_ptr<const Field>(std::uint64_t episode)>;

  // Starts episodes 0..size-1.
  Lockstep(int size, Worlds worlds);

  // Replaces every slot's episode with a new one, numbered on from those started so far.
  void restart();
  // Flies one step of every slot's episode, slot i by actions[i * K .. i * K + K - 1] with K =
  // actions_per_slot() (size() * K of them).
  void step(std::span<const Action> actions);

  int size() const { return static_cast<int>(slots_.size()); }
  // 1 for lone UAVs, the fleet's size for fleets.
  int actions_per_slot() const { return per_slot_; }
  // Episodes started so far.
  std::uint64_t started() const { return started_; }

  // The running episode in `slot`: its number, its world and its state.
  std::uint64_t episode(int slot) const { return at(slot).episode; }
  const Field& world(int slot) const { return *at(slot).world; }
  const State& state(int slot) const { return at(slot).state; }
  // What the slot's last step did; not done before the first step of a new start.
  const Result& last(int slot) const { return at(slot).last; }
  // Whether the slot's last step ended its episode.
  bool ended(int slot) const { return at(slot).ended; }
  // When ended(slot): the episode that ended on it, as it ended, and its world.
  const State& ended_state(int slot) const { return at(slot).ended_state; }
  const Field& ended_world(int slot) const { return *at(slot).ended_world; }

  // Member templates, so that the explicit instantiation of a fleet's stepper leaves them out
  // (clang instantiates a constrained member of an explicitly instantiated class regardless).
  template <class S = State>
    requires std::same_as<S, EpisodeState>
  Present present(int slot) const {
    return {world(slot), state(slot)};
  }
  // When last(slot).done(): the episode that ended on it, as it ended.
  template <class S = State>
    requires std::same_as<S, EpisodeState>
  Present ended_present(int slot) const {
    return {ended_world(slot), ended_state(slot)};
  }

 private:
  struct Slot {
    std::uint64_t episode = 0;
    std::shared_ptr<const Field> world;
    State state;
    Result last;
    bool ended = false;
    std::shared_ptr<const Field> ended_world;
    State ended_state;
  };

  const Slot& at(int slot) const { return slots_[static_cast<std::size_t>(slot)]; }
  // Puts the next episode into `slot`.
  void begin(Slot& slot);

  Worlds worlds_;
  std::vector<Slot> slots_;
  int per_slot_ = 1;
  std::uint64_t started_ = 0;
};

using LockstepEpisodes = Lockstep<EpisodeState>;
using LockstepFleets = Lockstep<FleetState>;

extern template class Lockstep<EpisodeState>;
extern template class Lockstep<FleetState>;

}  // namespace farlab
