#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace farlab {

// One row of a preset (Sec. IV-A, Table IV): how many PoIs, fire sources and obstacles.
struct Configuration {
  int pois = 0;
  int fires = 0;
  int obstacles = 0;
  friend bool operator==(const Configuration&, const Configuration&) = default;
};

// A scenario preset of the paper: a square grid and its three configurations, hardest first.
struct Preset {
  std::string_view name;
  int side = 0;
  std::span<const Configuration> configurations;
};

// forest8, forest10, forest12.
std::span<const Preset> presets();
// The preset of that name, if any.
const Preset* find_preset(std::string_view name);
// The preset's configuration with that many PoIs, if any.
std::optional<Configuration> find_configuration(const Preset& preset, int pois);
// The presets' names as a message lists them: "forest8, forest10 or forest12".
std::string preset_names();
// A preset's PoI counts, row by row, as a message lists them: "16, 8, 4".
std::string preset_poi_counts(const Preset& preset);

}  // namespace farlab
