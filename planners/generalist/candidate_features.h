#pragma once

#include <Eigen/Core>

#include <array>
#include <string_view>
#include <vector>

#include "sim/present.h"

namespace farlab {

// Shortest flights on the present's grid (SPEC section 11): the fire of the moment blocks, as do
// fire sources and obstacles, and the PoIs stand where they stand now. The generalist plans on
// it as if the fire stayed as it is.
class PresentPaths {
 public:
  // `present` must outlive it.
  explicit PresentPaths(const Present& present);

  const Present& present() const { return *present_; }
  // The PoIs waiting in the present, ascending.
  const std::vector<int>& waiting() const { return waiting_; }
  // Steps from `cell` to waiting PoI `poi` (-1: the base); -1 if unreachable.
  int steps(int cell, int poi) const { return to_[poi + 1][cell]; }
  // A first move of a shortest flight from `cell` to `poi` (-1: the base), one that enters no
  // other waiting PoI where a shortest flight can. Precondition: reachable and not there yet.
  Action toward(int cell, int poi) const;
  // Whether flying into `cell` now is a collision.
  bool blocked(int cell) const { return closed_[cell] != 0; }
  // The waiting PoI standing on `cell` now, or -1.
  int waiting_at(int cell) const { return waiting_at_[cell]; }

 private:
  const Present* present_;
  std::vector<int> waiting_;
  std::vector<std::uint8_t> closed_;     // per cell: no flight enters it now
  std::vector<int> waiting_at_;          // per cell: the waiting PoI standing on it, or -1
  std::vector<std::vector<int>> to_;     // [poi + 1][cell]; empty for PoIs not waiting
};

// Where a route being planned stands after its choices so far: the UAV's cell, battery and
// steps, and the PoIs taken (visited, lost or routed), counted as if the flight met no PoI on
// its legs.
struct Decision {
  int cell = 0;
  double battery = 0;
  int steps = 0;
  int unvisited_low = 0;  // N_LR of Eq. 13
  PoiSet taken;

  // The present's own.
  static Decision of(const Present& present);
};

// The generalist's view of one candidate next target, each feature normalised to mean the same
// on any grid up to 16 x 16 and any PoI count up to 64 (docs/generalist.md). In this order:
//   steps_there    shortest steps from the UAV to it, / (width + height)
//   steps_home     from it to the base, / (width + height)
//   nearest_gap    steps_there minus the nearest PoI candidate's, / (width + height)
//   high, moderate, low   its risk class now (Eq. 3), one-hot; all 0 for home
//   reward_share   its visit reward (Eq. 13) / the largest among the PoI candidates; 0 for home
//   battery_after  battery left after it and the flight home, / CE
//   cost_share     the energy of it and the flight home, / the battery now
//   neighbours     other untaken waiting PoIs within 3 steps of it, / 8, at most 1
//   is_home        1 for the base (land), else 0
//   battery_now    battery now / CE (the same for every candidate)
//   waiting_share  untaken waiting PoIs / the field's PoIs (the same for every candidate)
//   options_share  PoI candidates / untaken waiting PoIs (the same for every candidate)
inline constexpr int kFeatureCount = 14;
const std::array<std::string_view, kFeatureCount>& feature_names();

// One row of features per candidate next target of a decision: every untaken waiting PoI the
// battery can still reach and come home from (landing may use the last of it, as route_lands
// counts), then the base.
struct Candidates {
  std::vector<int> pois;  // PoI index per row; -1 for the base, always the last row
  std::vector<int> steps_there;
  Eigen::Matrix<double, Eigen::Dynamic, kFeatureCount, Eigen::RowMajor> features;
  int size() const { return static_cast<int>(pois.size()); }
};
Candidates candidates(const PresentPaths& paths, const Decision& decision);

// The decision after flying to candidate `row` of `options` (the base: unchanged but the cell,
// battery and steps).
Decision after(const PresentPaths& paths, const Decision& decision, const Candidates& options, int row);

}  // namespace farlab
