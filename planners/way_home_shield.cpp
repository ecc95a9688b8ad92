#include "planners/way_home_shield.h"

#include <algorithm>
#include <cmath>

#include "planners/way_home.h"
#include "sim/fire_random.h"

namespace farlab {

ForecastRequest shield_forecast(const Present& present, const ShieldParams& params, std::uint64_t seed) {
  const EpisodeState& now = present.state();
  // The last move a flight may make reads the fire of the tick after its previous step.
  const int last_tick = (WayHome::last_move(present) - 1) / present.field().tick_every();
  return {params.shield_members, std::max(0, last_tick - now.tick),
          mix(mix(seed) ^ static_cast<std::uint64_t>(now.steps))};
}

int members_allowed_to_close(const ShieldParams& params, const Forecast& forecast) {
  return static_cast<int>(std::floor(params.shield_risk * params.shield_members / std::max(1, forecast.ticks())));
}

ShieldedAction shield_action(const Present& present, Action policy, const ShieldParams& params, std::uint64_t seed,
                             const FleetTraffic& traffic) {
  if (!params.shield || !present.field().dynamic()) return {policy, false};
  const auto flown = [&traffic](Action a) { return traffic.flown ? traffic.flown(a) : a; };
  const Forecast forecast = forecast_fire(present, shield_forecast(present, params, seed));
  const WayHome home(present, forecast, traffic.held);
  const Action own = flown(policy);
  if (home.keeps(own, members_allowed_to_close(params, forecast))) return {own, false};
  // The most robust way home, the policy's own action if none is more: while any action keeps a
  // way home in 1 - shield_risk of the members this is one of them, and when none does it is
  // still the UAV's best chance (the policy's action may fly on into the pocket). A move another
  // UAV is in the way of is judged as the wait or the step aside that the UAV flies instead.
  // Each action flown is counted once: in a fleet several may be flown as the same wait.
  const auto bit = [](Action a) { return static_cast<unsigned>(1u << static_cast<int>(a)); };
  unsigned counted = bit(own);
  ShieldedAction best{own, false};
  WayHomeCount best_count = home.count(own);
  for (Action a : {Action::North, Action::East, Action::South, Action::West, Action::Land}) {
    const Action fa = flown(a);
    if (counted & bit(fa)) continue;
    counted |= bit(fa);
    const WayHomeCount c = home.count(fa);
    if (c.holds > best_count.holds || (c.holds == best_count.holds && c.landing_steps < best_count.landing_steps)) {
      best = {fa, true};
      best_count = c;
    }
  }
  return best;
}

WayHomeShield::WayHomeShield(const Planner& planner, const Field& world)
    : params_(shield_params(planner.values())),
      seed_(planner.seed()),
      // The clairvoyant oracle's flight on its own realisation is that fire's exact way home.
      active_(params_.shield && world.dynamic() &&
              !(planner.clairvoyant() && world.scenario() == planner.field().scenario())) {}

ShieldedAction WayHomeShield::filter(const Present& present, Action policy, const FleetTraffic& traffic) const {
  if (!active_) return {policy, false};
  return shield_action(present, policy, params_, seed_, traffic);
}

}  // namespace farlab
