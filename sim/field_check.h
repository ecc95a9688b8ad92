#pragma once

#include <string>
#include <vector>

#include "sim/scenario.h"

namespace farlab {

// Why a painted field cannot be flown as intended.
enum class FieldIssueKind {
  PoiOnBlockedCell,  // a PoI on a fire, an obstacle or the base
  BaseWalledIn,      // no free neighbour to take off to (no-fly cells wall it in too)
  UnreachablePoi,    // no path from the base that avoids fire, obstacles and no-fly cells
  PoiBeyondBattery,  // even alone, flying there and home takes more than CE (or max_steps)
};

// One finding, with the cells to highlight and a line to print.
struct FieldIssue {
  FieldIssueKind kind;
  std::vector<Cell> cells;
  std::string message;
};

// Everything that keeps PoIs from being rescued on a hand-painted field, in the order of
// FieldIssueKind; empty for a field where every PoI can be reached and brought home.
// Precondition: every cell of the scenario lies inside its field.
std::vector<FieldIssue> check_field(const Scenario& scenario);

}  // namespace farlab
