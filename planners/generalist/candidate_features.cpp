#include "planners/generalist/candidate_features.h"

#include <algorithm>
#include <optional>

#include "sim/grid_distances.h"

namespace farlab {

PresentPaths::PresentPaths(const Present& present) : present_(&present) {
  const FieldDefinition& f = present.field();
  closed_.assign(f.closed().begin(), f.closed().end());
  for (int cell : present.burning_cells()) closed_[cell] = 1;
  waiting_at_.assign(static_cast<std::size_t>(f.cell_count()), -1);
  to_.resize(static_cast<std::size_t>(f.poi_count()) + 1);
  grid_distances(f.width(), f.height(), closed_, f.base_index(), to_[0]);
  for (int poi = 0; poi < f.poi_count(); ++poi) {
    if (!present.waiting(poi)) continue;
    waiting_.push_back(poi);
    waiting_at_[present.poi_cell(poi)] = poi;
    grid_distances(f.width(), f.height(), closed_, present.poi_cell(poi), to_[poi + 1]);
  }
}

Action PresentPaths::toward(int cell, int poi) const {
  const FieldDefinition& f = present_->field();
  const std::vector<int>& d = to_[poi + 1];
  std::optional<Action> fallback;
  for (int a = 0; a < 4; ++a) {
    const int next = f.target(cell, static_cast<Action>(a));
    if (next < 0 || d[next] != d[cell] - 1) continue;
    const int there = waiting_at_[next];
    if (there >= 0 && there != poi) {
      if (!fallback) fallback = static_cast<Action>(a);
      continue;
    }
    return static_cast<Action>(a);
  }
  return *fallback;
}

Decision Decision::of(const Present& present) {
  const EpisodeState& s = present.state();
  return {s.cell, s.battery, s.steps, s.unvisited_low, s.visited.plus(s.lost)};
}

const std::array<std::string_view, kFeatureCount>& feature_names() {
  static const std::array<std::string_view, kFeatureCount> names = {
      "steps_there",   "steps_home",  "nearest_gap", "high",        "moderate",
      "low",           "reward_share", "battery_after", "cost_share", "neighbours",
      "is_home",       "battery_now", "waiting_share", "options_share"};
  return names;
}

namespace {

// Within this many steps another waiting PoI counts as a neighbour of a candidate.
constexpr int kNeighbourSteps = 3;
constexpr double kNeighbourScale = 8;

}  // namespace

Candidates candidates(const PresentPaths& paths, const Decision& decision) {
  const Present& present = paths.present();
  const FieldDefinition& f = present.field();
  const Params& p = f.params();
  const double span = f.width() + f.height();
  std::vector<int> untaken;
  for (int poi : paths.waiting())
    if (!decision.taken.contains(poi)) untaken.push_back(poi);

  Candidates out;
  std::vector<double> cost;
  for (int poi : untaken) {
    const int there = paths.steps(decision.cell, poi);
    const int home = paths.steps(present.poi_cell(poi), -1);
    if (there < 0 || home < 0) continue;
    const double energy = (there + home) * p.E_base + p.alpha;
    if (decision.battery - energy <= kEmptyBattery) continue;
    if (p.max_steps && decision.steps + there + home + 1 > *p.max_steps) continue;
    out.pois.push_back(poi);
    out.steps_there.push_back(there);
    cost.push_back(energy);
  }
  const int poi_candidates = static_cast<int>(out.pois.size());
  // Home stays a choice where the fire of now has closed the way to it: the flight hovers, and
  // the shield looks for a way home.
  const int home = std::max(0, paths.steps(decision.cell, -1));
  out.pois.push_back(-1);
  out.steps_there.push_back(home);
  cost.push_back(home * p.E_base);

  // Without a PoI candidate the base is the nearest.
  const int nearest = poi_candidates > 0 ? *std::min_element(out.steps_there.begin(), out.steps_there.end() - 1) : home;
  double best_reward = 0;
  for (int k = 0; k < poi_candidates; ++k)
    best_reward = std::max(best_reward, visit_reward(p, present.risk(out.pois[k]), decision.unvisited_low));

  out.features.setZero(out.size(), kFeatureCount);
  for (int k = 0; k < out.size(); ++k) {
    const int poi = out.pois[k];
    auto row = out.features.row(k);
    row[0] = out.steps_there[k] / span;
    row[2] = (out.steps_there[k] - nearest) / span;
    row[7] = (decision.battery - cost[k]) / p.CE;
    row[8] = decision.battery > 0 ? cost[k] / decision.battery : 1.0;
    row[11] = decision.battery / p.CE;
    row[12] = static_cast<double>(untaken.size()) / std::max(1, f.poi_count());
    row[13] = untaken.empty() ? 0.0 : static_cast<double>(poi_candidates) / static_cast<double>(untaken.size());
    if (poi < 0) {
      row[10] = 1;
      continue;
    }
    const int cell = present.poi_cell(poi);
    row[1] = paths.steps(cell, -1) / span;
    const Risk risk = present.risk(poi);
    row[3 + static_cast<int>(risk)] = 1;
    row[6] = best_reward > 0 ? visit_reward(p, risk, decision.unvisited_low) / best_reward : 0.0;
    int neighbours = 0;
    for (int other : untaken) {
      if (other == poi) continue;
      const int d = paths.steps(cell, other);
      if (d >= 0 && d <= kNeighbourSteps) ++neighbours;
    }
    row[9] = std::min(1.0, neighbours / kNeighbourScale);
  }
  return out;
}

Decision after(const PresentPaths& paths, const Decision& decision, const Candidates& options, int row) {
  const Present& present = paths.present();
  const Params& p = present.field().params();
  Decision next = decision;
  const int poi = options.pois[row];
  next.steps += options.steps_there[row];
  next.battery -= options.steps_there[row] * p.E_base;
  if (poi < 0) {
    next.cell = present.field().base_index();
    return next;
  }
  next.cell = present.poi_cell(poi);
  next.battery -= p.alpha;
  next.taken.insert(poi);
  if (present.risk(poi) == Risk::Low) --next.unvisited_low;
  return next;
}

}  // namespace farlab
