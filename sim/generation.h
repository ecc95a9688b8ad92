#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/presets.h"
#include "sim/scenario.h"

namespace farlab {

// What to draw: a field size, how many of each thing, and the seed.
struct GenerationRequest {
  int width = 8;
  int height = 8;
  Configuration counts;
  std::uint64_t seed = 0;
  Cell base{0, 0};
  std::vector<Cell> no_fly;  // the field's shape: cells outside it, never drawn on
  Params params;
  std::string name;  // empty: a name made from the request
};

// Draws fires, then obstacles, then PoIs, each uniformly on distinct free non-base cells of the
// shape (cells that are not no-fly, SPEC sections 1 and 8); a draw with any PoI unreachable from the base is redrawn
// from the same stream. A pure function of the request, the same on every machine. Throws std::invalid_argument when
// the request cannot be met.
Scenario generate_scenario(const GenerationRequest& request);

// The scenario of a preset's configuration for a seed, named like "forest8-16-8-4-s7".
Scenario generate_preset_scenario(const Preset& preset, const Configuration& configuration, std::uint64_t seed);

}  // namespace farlab
