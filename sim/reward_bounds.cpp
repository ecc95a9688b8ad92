#include "sim/reward_bounds.h"

#include <algorithm>

#include "sim/episode.h"

namespace farlab {

RewardBounds reward_bounds(const FieldDefinition& field) {
  RewardBounds b;
  const auto part = [](RewardPart p) { return static_cast<int>(p); };
  b.high[part(RewardPart::End)] = 2.0 * field.poi_count();  // Eq. 11, every PoI visited
  // Eq. 13 pays most for a PoI of the dearest class while the most LR PoIs wait. Where the fire
  // spreads a PoI's class changes with it, so any PoI but the one visited may be LR by then.
  const bool spreads = field.dynamic();
  const int most_low = spreads ? std::max(field.poi_count() - 1, 0) : field.count(Risk::Low);
  const auto present = [&](Risk risk) { return field.poi_count() > 0 && (spreads || field.count(risk) > 0); };
  double poi = 0;
  for (const Risk risk : {Risk::High, Risk::Moderate, Risk::Low})
    if (present(risk)) poi = std::max(poi, visit_reward(field.params(), risk, most_low));
  b.high[part(RewardPart::Poi)] = poi;
  b.low[part(RewardPart::Col)] = field.collision_reward();  // Eq. 12 (G is never negative)
  b.low[part(RewardPart::Pow)] = field.blind_reward();      // Eq. 14
  return b;
}

}  // namespace farlab
