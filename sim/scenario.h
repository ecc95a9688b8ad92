#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/cell.h"
#include "sim/dynamics.h"
#include "sim/params.h"

namespace farlab {

inline constexpr int kMinFieldSide = 2;
inline constexpr int kMaxFieldSide = 64;
// Visited sets are fixed-size bitsets so episode states copy cheaply (see poi_set.h).
inline constexpr int kMaxPois = 256;
// The largest fleet a scenario may carry (SPEC section 10).
inline constexpr int kMaxFleet = 8;

// A scenario as a user paints it or a file holds it: plain, editable data.
// The Field constructor compiles it into the immutable definition an episode runs on.
struct Scenario {
  std::string name;
  int width = 8;
  int height = 8;
  Cell base{0, 0};
  std::vector<Cell> fires;
  std::vector<Cell> obstacles;
  std::vector<Cell> pois;
  std::vector<Cell> no_fly;  // outside the area the UAV may fly (SPEC section 8); nothing stands there
  Params params;
  std::optional<Dynamics> dynamics;  // spreading fire (SPEC section 7); none: a static field
  int fleet = 1;                      // UAVs flying from the base (SPEC section 10)

  friend bool operator==(const Scenario&, const Scenario&) = default;
};

// What makes a scenario invalid, with the field named as in the scenario file
// ("width", "fires[2]", "params.CE").
struct ScenarioProblem {
  std::string field;
  std::string message;
};

// The first problem that makes the scenario impossible to run (SPEC section 5):
// sizes outside 2..64, cells outside the field, duplicated or shared by two kinds,
// too many PoIs, a fleet outside 1..8, out-of-range parameters or dynamics, a fire that would tick too often; a no-fly cell
// that holds anything.
std::optional<ScenarioProblem> find_scenario_problem(const Scenario& scenario);

}  // namespace farlab
