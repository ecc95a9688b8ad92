#include "planners/generalist/order_flight.h"

namespace farlab {

namespace {

// The present's world with its fire frozen, for resolve_action.
struct FrozenWorld {
  const PresentPaths& paths;
  const EpisodeState& state;
  bool blocked(int cell) const { return paths.blocked(cell); }
  int waiting_poi(int cell) const {
    const int poi = paths.waiting_at(cell);
    return poi >= 0 && !state.visited.contains(poi) ? poi : -1;
  }
  Risk risk(int poi) const { return paths.present().risk(poi); }
};

}  // namespace

bool OrderFlight::better_than(const OrderFlight& other) const {
  const bool landed = end.end == EpisodeEnd::Landed, other_landed = other.end.end == EpisodeEnd::Landed;
  if (landed != other_landed) return landed;
  if (end.visited_count != other.end.visited_count) return end.visited_count > other.end.visited_count;
  return end.battery > other.end.battery;
}

OrderFlight fly_order(const PresentPaths& paths, const std::vector<int>& order) {
  const FieldDefinition& f = paths.present().field();
  OrderFlight flight;
  EpisodeState& s = flight.end;
  s = paths.present().state();
  const auto fly = [&](Action a) {
    flight.actions.push_back(a);
    detail::resolve_action(f, s, a, FrozenWorld{paths, s});
  };
  const auto fly_to = [&](int poi) {
    while (!s.done() && paths.steps(s.cell, poi) > 0) fly(paths.toward(s.cell, poi));
  };
  for (int poi : order)
    if (!s.visited.contains(poi)) fly_to(poi);
  fly_to(-1);
  if (!s.done()) fly(Action::Land);
  return flight;
}

}  // namespace farlab
