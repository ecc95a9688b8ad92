#include "planners/oracle/fleet_flight.h"

#include <algorithm>
#include <array>
#include <optional>

#include "sim/present.h"

namespace farlab {

namespace {

// A UAV's planned flight: its cell before each of its steps and after the last (cells[0] where it
// starts), and its actions.
struct Track {
  std::vector<int> cells;
  std::vector<Action> actions;
  bool planned = false;
};

class FleetFlier {
 public:
  FleetFlier(const Field& field, const FleetState& from, std::span<const int> ignition)
      : f_(field), from_(from), ignition_(ignition), tracks_(static_cast<std::size_t>(from.size())) {
    for (int u = 0; u < from.size(); ++u) tracks_[u].cells = {from.uav(u).cell};
  }

  void plan(int v, const std::vector<int>& order) {
    const EpisodeState view = from_.view(v);
    const Present present(f_, view);
    const Params& p = f_.params();
    // The most moves after which the UAV, with every planned visit made, still lands.
    int last = 0;
    const auto lands_after = [&](int moves) {
      if (p.max_steps && from_.steps() + moves + 1 > *p.max_steps) return false;
      return view.battery - (moves * p.E_base + static_cast<double>(order.size()) * p.alpha) > kEmptyBattery;
    };
    while (lands_after(last + 1)) ++last;
    // Of the earliest legs, one that crosses no waiting PoI; else none of another UAV's or of no
    // UAV's (its own further PoIs are then visited early); else any.
    std::vector<std::uint8_t> closed(f_.cell_count(), 0), others(f_.cell_count(), 0);
    for (int poi = 0; poi < f_.poi_count(); ++poi)
      if (present.waiting(poi)) closed[present.poi_cell(poi)] = others[present.poi_cell(poi)] = 1;
    for (int poi : order)
      if (present.waiting(poi)) others[present.poi_cell(poi)] = 0;
    const std::vector<std::uint8_t> open(f_.cell_count(), 0);
    Track& track = tracks_[v];
    const auto fly = [&](const std::vector<Action>& actions) {
      for (Action a : actions) {
        const int at = track.cells.back(), to = f_.target(at, a);
        track.cells.push_back(a == Action::Land || to < 0 ? at : to);
        track.actions.push_back(a);
      }
    };
    const auto way_to = [&](int target) {
      std::optional<std::vector<Action>> best;
      for (const std::vector<std::uint8_t>* kept : std::array<const std::vector<std::uint8_t>*, 3>{&closed, &others, &open})
        if (auto leg = leg_to(v, target, *kept, true, last); leg && (!best || leg->size() < best->size()))
          best = std::move(leg);
      return best;
    };
    // A PoI a UAV planned before crosses is visited by it or by this one, whichever comes first.
    std::vector<std::uint8_t> crossed(f_.cell_count(), 0);
    for (const Track& other : tracks_)
      if (other.planned)
        for (int cell : other.cells) crossed[cell] = 1;
    const auto visited_on = [&](const std::vector<Action>& leg) {
      int at = track.cells.back();
      for (Action a : leg)
        if (const int to = f_.target(at, a); a != Action::Land && to >= 0) closed[to] = others[to] = 0, at = to;
    };
    for (int poi : order) {
      const int target = present.poi_cell(poi);
      if (!present.waiting(poi) || !closed[target] || crossed[target]) continue;  // visited on the way
      if (const auto leg = way_to(target)) {
        visited_on(*leg);
        fly(*leg);
      }
    }
    std::optional<std::vector<Action>> home = way_to(f_.base_index());
    if (!home) home = leg_to(v, f_.base_index(), open, false, last);
    if (home) {
      fly(*home);
      fly({Action::Land});
    } else {
      // No way home at all: it hovers until the battery is spent.
      fly(std::vector<Action>(static_cast<std::size_t>(last + 1), Action::Land));
    }
    track.planned = true;
  }

  std::vector<JointAction> joint() const {
    std::size_t steps = 0;
    for (int u = 0; u < from_.size(); ++u)
      if (from_.uav(u).flying()) steps = std::max(steps, tracks_[u].actions.size());
    std::vector<JointAction> out(steps);
    for (std::size_t i = 0; i < steps; ++i) {
      out[i].fill(Action::Land);
      for (int u = 0; u < from_.size(); ++u)
        if (from_.uav(u).flying() && i < tracks_[u].actions.size()) out[i][u] = tracks_[u].actions[i];
    }
    return out;
  }

 private:
  // Whether UAV v may stand on `cell` after its t-th step (t from 1, counted from `from`) without
  // meeting a UAV planned before it: UAV u moves before v within a step when u < v.
  bool free_for(int v, int cell, int t) const {
    if (cell == f_.base_index()) return true;
    for (int u = 0; u < from_.size(); ++u) {
      if (u == v || !from_.uav(u).flying()) continue;
      const Track& track = tracks_[u];
      if (!track.planned) {
        // Not planned yet: it stands where it is until its first move.
        if (t == 1 && track.cells.front() == cell) return false;
        continue;
      }
      const int len = static_cast<int>(track.actions.size());
      const auto at = [&](int i) { return track.cells[std::min(i, len)]; };
      // u < v: u stands on the cell as v arrives, or moves into it while v is there.
      if (u < v && t < len && (at(t) == cell || at(t + 1) == cell)) return false;
      // u > v: u has not moved yet as v arrives, or moves into it after v did.
      if (u > v && t - 1 < len && (at(t - 1) == cell || at(t) == cell)) return false;
    }
    return true;
  }

  // Whether a move into `cell` made after t steps (counted from `from`) is a collision with fire
  // or an obstacle.
  bool blocks(int cell, int t) const {
    if (f_.blocked(cell)) return true;
    return !ignition_.empty() && ignition_[cell] <= (from_.steps() + t) / f_.tick_every();
  }

  // The latest step after which a UAV planned so far still moves.
  int last_planned_move() const {
    int latest = 1;
    for (const Track& track : tracks_)
      if (track.planned) latest = std::max(latest, static_cast<int>(track.actions.size()) + 1);
    return latest;
  }

  // The earliest flight of UAV v from the end of its track to `target`, entering no cell
  // `closed` marks but the target and, with `keep_clear`, meeting no UAV planned before it;
  // arriving after at most `last` steps from `from`.
  std::optional<std::vector<Action>> leg_to(int v, int target, const std::vector<std::uint8_t>& closed,
                                            bool keep_clear, int last) const {
    const Track& track = tracks_[v];
    const int start = track.cells.back(), t0 = static_cast<int>(track.actions.size());
    if (start == target) return std::vector<Action>{};
    const int cells = f_.cell_count(), settled = last_planned_move();
    // from[k][cell]: the cell before it at step t0 + k + 1 and the action, or -1 unreached.
    std::vector<std::vector<std::pair<int, Action>>> from;
    std::vector<int> layer = {start}, next;
    std::vector<std::uint8_t> in_layer(cells, 0);
    in_layer[start] = 1;
    for (int t = t0; t < last && !layer.empty(); ++t) {
      from.emplace_back(cells, std::pair{-1, Action::Land});
      auto& came = from.back();
      next.clear();
      const auto arrive = [&](int at, int to, Action a) {
        if (came[to].first >= 0 || (keep_clear && !free_for(v, to, t + 1))) return;
        came[to] = {at, a};
        next.push_back(to);
      };
      for (int at : layer) {
        for (Action a : {Action::North, Action::East, Action::South, Action::West}) {
          const int to = f_.target(at, a);
          if (to >= 0 && !blocks(to, t) && (!closed[to] || to == target)) arrive(at, to, a);
        }
        // Hovering: L off the base; on the base only a move out of the field, if there is one.
        if (at != f_.base_index()) {
          arrive(at, at, Action::Land);
        } else {
          for (Action a : {Action::North, Action::East, Action::South, Action::West})
            if (f_.target(at, a) < 0) {
              arrive(at, at, a);
              break;
            }
        }
      }
      if (came[target].first >= 0) {
        std::vector<Action> actions;
        for (int k = static_cast<int>(from.size()) - 1, at = target; k >= 0; --k) {
          actions.push_back(from[k][at].second);
          at = from[k][at].first;
        }
        std::reverse(actions.begin(), actions.end());
        return actions;
      }
      // Past every planned UAV's flight the fire only closes cells: a layer that stays as it was
      // never reaches further.
      bool same = next.size() == layer.size();
      for (int to : next) same = same && in_layer[to];
      for (int at : layer) in_layer[at] = 0;
      for (int to : next) in_layer[to] = 1;
      if (same && t + 1 > settled) break;
      layer.swap(next);
    }
    return std::nullopt;
  }

  const Field& f_;
  const FleetState& from_;
  std::span<const int> ignition_;
  std::vector<Track> tracks_;
};

}  // namespace

std::vector<JointAction> fly_routes(const Field& field, const FleetState& from, std::span<const int> ignition,
                                    const std::vector<std::vector<int>>& orders, const std::vector<int>& plan_order) {
  FleetFlier flier(field, from, ignition);
  for (int u : plan_order)
    if (from.uav(u).flying()) flier.plan(u, orders[u]);
  return flier.joint();
}

}  // namespace farlab
