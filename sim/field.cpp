#include "sim/field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace farlab {

FieldDefinition::FieldDefinition(Scenario scenario) : scenario_(std::move(scenario)) {
  if (auto problem = find_scenario_problem(scenario_))
    throw std::invalid_argument(problem->field + ": " + problem->message);
  const int n = cell_count();
  kind_.assign(n, CellKind::Free);
  code_.assign(n, kFreeCode);
  for (Cell c : scenario_.fires) {
    kind_[index(c)] = CellKind::Fire;
    fire_sources_.push_back(index(c));
  }
  std::sort(fire_sources_.begin(), fire_sources_.end());
  for (Cell c : scenario_.obstacles) kind_[index(c)] = CellKind::Obstacle;
  for (Cell c : scenario_.no_fly) kind_[index(c)] = CellKind::NoFly;
  closed_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    if (kind_[i] == CellKind::Fire || kind_[i] == CellKind::Obstacle) code_[i] = kBlockedCode;
    closed_[i] = kind_[i] != CellKind::Free;
  }
  base_index_ = index(scenario_.base);
  kind_[base_index_] = CellKind::Base;
  closed_[base_index_] = 0;

  for (Cell c : scenario_.pois) {
    const double d = distance_to_nearest_fire(c, scenario_.fires);
    const Risk risk = classify_risk(d, scenario_.params);
    code_[index(c)] = static_cast<std::int16_t>(pois_.size());
    pois_.push_back({c, risk, d});
    ++risk_count_[static_cast<int>(risk)];
  }

  target_.resize(static_cast<std::size_t>(n) * kActionCount);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < kActionCount; ++a) {
      const Cell from = cell(i), to{from.x + kActionDx[a], from.y + kActionDy[a]};
      target_[i * kActionCount + a] = inside(to) && kind_[index(to)] != CellKind::NoFly ? index(to) : -1;
    }

  // M*M: width*height for non-square fields, less the no-fly cells on irregular ones.
  area_ = n - static_cast<int>(scenario_.no_fly.size());
  blind_reward_ = -0.15 / area_;
  collision_reward_ = -scenario_.params.G / area_;
  if (scenario_.dynamics) {
    fire_model_ = *scenario_.dynamics;
    fire_model_.seed = 0;
  }
}

Field::Field(Scenario scenario) : FieldDefinition(std::move(scenario)) {
  if (dynamic()) compile_dynamics();
}

void Field::compile_dynamics() {
  fire_ = FireTimeline(scenario_);
  if (flee()) return;  // PoIs move with the UAV's episode: their classes are worked out then
  // Fire only grows, so each PoI's class only rises: two ticks describe it.
  const std::span<const Poi> start = pois();
  moderate_tick_.assign(start.size(), kNeverBurns);
  high_tick_.assign(start.size(), kNeverBurns);
  const int last = fire_.last_tick();
  for (std::size_t k = 0; k < start.size(); ++k)
    for (int c : fire_.burning_cells(last)) {
      const long dx = c % width() - start[k].cell.x, dy = c / width() - start[k].cell.y;
      const Risk risk = classify_risk(std::sqrt(static_cast<double>(dx * dx + dy * dy)), scenario_.params);
      const int t = fire_.ignition_tick(c);
      if (risk == Risk::High) high_tick_[k] = std::min(high_tick_[k], t);
      if (risk != Risk::Low) moderate_tick_[k] = std::min(moderate_tick_[k], t);
    }
  burnt_.assign(last + 1, PoiSet());
  low_.assign(last + 1, PoiSet());
  for (int t = 0; t <= last; ++t)
    for (int k = 0; k < poi_count(); ++k) {
      if (fire_.burning(index(start[k].cell), t)) burnt_[t].insert(k);
      if (t < moderate_tick_[k]) low_[t].insert(k);
    }
}

Risk Field::poi_risk(int poi, int tick) const {
  if (tick >= high_tick_[poi]) return Risk::High;
  if (tick >= moderate_tick_[poi]) return Risk::Moderate;
  return Risk::Low;
}

}  // namespace farlab
