#include "sim/poi_share.h"

#include "sim/world.h"

namespace farlab {

std::shared_ptr<const Field> share_field(const Field& field, std::span<const int> keep) {
  Scenario s = field.scenario();
  s.pois.clear();
  for (const int poi : keep) s.pois.push_back(field.scenario().pois[poi]);
  s.fleet = 1;
  return std::make_shared<const Field>(std::move(s));
}

PoiShare Present::share(std::vector<int> keep) const {
  auto field = share_field(*world_, keep);
  return {std::move(field), std::move(keep)};
}

EpisodeState PoiShare::state_of(const EpisodeState& view) const {
  EpisodeState s = start_episode(*share_);
  s.cell = view.cell;
  s.steps = view.steps;
  s.collisions = view.collisions;
  s.battery = view.battery;
  s.end = view.end;
  s.tick = view.tick;
  s.unvisited_low = 0;
  for (int i = 0; i < static_cast<int>(keep_.size()); ++i) {
    const int poi = keep_[i];
    // Counted as a lone flight of the share counts its visits, whoever made them: the learner's
    // input (visited/PoIs) never saw this UAV's visits of other shares' PoIs, nor a share's PoI
    // taken by another UAV left out (DDQN's fleets looped on such inputs until their batteries emptied).
    if (view.visited.contains(poi)) {
      s.visited.insert(i);
      ++s.visited_count;
    }
    if (view.lost.contains(poi)) {
      s.lost.insert(i);
      ++s.lost_count;
    }
    if (share_->flee()) s.poi_cells[i] = view.poi_cells[poi];
  }
  for (int i = 0; i < static_cast<int>(keep_.size()); ++i)
    if (poi_waiting(s, i) && poi_risk(*share_, s, i) == Risk::Low) ++s.unvisited_low;
  return s;
}

}  // namespace farlab
