#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/cell.h"
#include "sim/fire_timeline.h"
#include "sim/poi_set.h"
#include "sim/risk.h"
#include "sim/scenario.h"

namespace farlab {

// NoFly: outside the area the UAV may fly (SPEC section 8); flying there is like leaving the field.
enum class CellKind : std::uint8_t { Free, Fire, Obstacle, Base, NoFly };

// A PoI with its risk class (Eq. 3) for the field's fire sources (the start, on a dynamic field).
struct Poi {
  Cell cell;
  Risk risk = Risk::Low;
  double fire_distance = 0;  // to the nearest fire cell centre; infinite without fires
};

// The immutable definition of a field, compiled once from a valid scenario: cell kinds, PoI
// lookup, the risk classes at the start, the per-step rewards of Eqs. 12 and 14 and, on a dynamic
// field, the fire's model without its seed. It is what every planner may know (SPEC section 11);
// the fire's realisation is Field's.
class FieldDefinition {
 public:
  // Throws std::invalid_argument naming the problem if the scenario is invalid.
  explicit FieldDefinition(Scenario scenario);

  const Params& params() const { return scenario_.params; }
  int width() const { return scenario_.width; }
  int height() const { return scenario_.height; }
  int cell_count() const { return scenario_.width * scenario_.height; }

  int index(Cell c) const { return c.y * scenario_.width + c.x; }
  Cell cell(int index) const { return {index % scenario_.width, index / scenario_.width}; }
  bool inside(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width() && c.y < height(); }
  CellKind kind(int index) const { return kind_[index]; }
  // Fire sources and obstacles: flying into one is a collision (a dynamic field adds the fire of the moment).
  bool blocked(int index) const { return code_[index] == kBlockedCode; }
  // 1 for every cell a flight never enters (fire, obstacle, no-fly), as grid_distances takes it.
  std::span<const std::uint8_t> closed() const { return closed_; }
  // M*M of Eqs. 12 and 14: the cells that are not no-fly.
  int area() const { return area_; }
  // The PoI standing on a cell at the start, or -1.
  int poi_at(int index) const { return code_[index] >= 0 ? code_[index] : -1; }
  int base_index() const { return base_index_; }
  // The cells burning at the start, by index.
  std::span<const int> fire_sources() const { return fire_sources_; }

  std::span<const Poi> pois() const { return pois_; }
  int poi_count() const { return static_cast<int>(pois_.size()); }
  int count(Risk risk) const { return risk_count_[static_cast<int>(risk)]; }

  // The cell an action flies to, or -1 when it would leave the field or enter a no-fly cell. Land stays.
  int target(int index, Action a) const { return target_[index * kActionCount + static_cast<int>(a)]; }

  double blind_reward() const { return blind_reward_; }          // Eq. 14: r_pow
  double collision_reward() const { return collision_reward_; }  // Eq. 12: r_col

  // The UAVs flying from the base (SPEC section 10): 1 unless the scenario carries a fleet.
  int fleet_size() const { return scenario_.fleet; }

  // Spreading fire (SPEC section 7): the scenario has dynamics.
  bool dynamic() const { return scenario_.dynamics.has_value(); }
  bool flee() const { return dynamic() && scenario_.dynamics->flee; }
  // Ticks after every this many steps; 0 on a static field.
  int tick_every() const { return dynamic() ? scenario_.dynamics->every : 0; }
  // How the fire spreads (every, p_burn, wind, flee) with the seed 0: the model, not the
  // realisation. Precondition: dynamic().
  const Dynamics& fire_model() const { return fire_model_; }
  // Whether a cell can ever burn: free cells, with or without a PoI (SPEC section 7).
  bool burnable(int index) const { return kind_[index] == CellKind::Free; }

 protected:
  static constexpr std::int16_t kFreeCode = -1;
  static constexpr std::int16_t kBlockedCode = -2;

  Scenario scenario_;

 private:
  std::vector<CellKind> kind_;
  std::vector<std::int16_t> code_;  // PoI index, kFreeCode or kBlockedCode: one load per step
  std::vector<std::int32_t> target_;
  std::vector<std::uint8_t> closed_;
  std::vector<int> fire_sources_;
  std::vector<Poi> pois_;
  std::array<int, kRiskCount> risk_count_{};
  int base_index_ = 0;
  int area_ = 0;
  double blind_reward_ = 0;
  double collision_reward_ = 0;
  Dynamics fire_model_;
};

// A field with its fire's realisation (SPEC section 7: scenario + dynamics.seed): what the
// simulator runs an episode on. Rollouts copy an EpisodeState, never the Field.
class Field : public FieldDefinition {
 public:
  // Throws std::invalid_argument naming the problem if the scenario is invalid.
  explicit Field(Scenario scenario);

  const Scenario& scenario() const { return scenario_; }
  // The realisation of the fire; nothing spreads on a static field.
  const FireTimeline& fire() const { return fire_; }
  // Without flee, where PoIs stay put: the class of PoI `poi` at fire tick `tick`.
  Risk poi_risk(int poi, int tick) const;
  // Without flee: the PoIs whose cell burns by `tick`, and those of class LR at `tick`.
  const PoiSet& burnt_pois(int tick) const { return burnt_[std::min(tick, fire_.last_tick())]; }
  const PoiSet& low_pois(int tick) const { return low_[std::min(tick, fire_.last_tick())]; }

 private:
  void compile_dynamics();

  FireTimeline fire_;
  std::vector<int> moderate_tick_, high_tick_;  // per PoI: the first tick of class MR (HR) or above
  std::vector<PoiSet> burnt_, low_;             // per tick 0..fire_.last_tick()
};

}  // namespace farlab
