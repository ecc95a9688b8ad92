#pragma once

#include <cstdint>
#include <functional>

#include "planners/planner.h"
#include "planners/shield_params.h"
#include "sim/forecast.h"

namespace farlab {

// What the shield made of a policy's action.
struct ShieldedAction {
  Action action = Action::Land;
  bool overrode = false;  // the shield chose another action than the policy's
};

// The forecast the shield judges a present on: `params.shield_members` members over the ticks
// the battery can still reach, drawn with the planner's seed mixed with the step, so that a
// flight is reproducible and each step's members are new.
ForecastRequest shield_forecast(const Present& present, const ShieldParams& params, std::uint64_t seed);

// How many of the forecast's members may lose the policy's way home at one step. shield_risk is
// the risk of a whole flight: a way home is lost only when the fire spreads, on a tick, and a
// flight may meet every tick its battery still reaches, so the risk is shared among those ticks
// (with 100 members and 0.01: none may lose it until the last tick).
int members_allowed_to_close(const ShieldParams& params, const Forecast& forecast);

// What a UAV's fleet does to its actions: the steps another UAV may hold it up on its way home
// (WayHome's `held`), and the action it flies for each it is given (the right of way).
struct FleetTraffic {
  int held = 0;
  std::function<Action(Action)> flown;  // empty: as given
};

// The way-home shield (SPEC section 11) on one step: the policy's action if it keeps a way home
// in all but members_allowed_to_close of the forecast's members; else the action that keeps one
// in the most members (ties: the policy's, then the one whose flights home land soonest, summed
// over the members; then N, E, S, W, L). Each action is judged as the UAV flies it in its fleet's
// `traffic`, and returned so. The policy's action stands untouched on a static field, whose way
// home never closes, and with the shield off.
ShieldedAction shield_action(const Present& present, Action policy, const ShieldParams& params, std::uint64_t seed,
                             const FleetTraffic& traffic = {});

// A planner's shield on its flights in one world: on where the planner's values turn it on, the
// world's fire spreads and the planner does not foresee that fire (Planner::clairvoyant on its own realisation).
class WayHomeShield {
 public:
  // Both must outlive it.
  WayHomeShield(const Planner& planner, const Field& world);
  bool active() const { return active_; }
  // The action to fly in `present`, a present of the world, instead of the policy's `policy`;
  // `traffic` as shield_action's.
  ShieldedAction filter(const Present& present, Action policy, const FleetTraffic& traffic = {}) const;

 private:
  ShieldParams params_;
  std::uint64_t seed_;
  bool active_;
};

}  // namespace farlab
