#include "sim/presets.h"

#include <array>

namespace farlab {

namespace {

// SPEC section 1: Table IV's "PoI [a,b]" / "Fire obstacles [b,c]" read as (PoIs, fires, obstacles).
constexpr std::array<Configuration, 3> kForest8 = {{{16, 8, 4}, {8, 4, 2}, {4, 2, 0}}};
constexpr std::array<Configuration, 3> kForest10 = {{{32, 16, 8}, {16, 8, 4}, {8, 4, 0}}};
constexpr std::array<Configuration, 3> kForest12 = {{{64, 32, 16}, {32, 16, 8}, {16, 8, 0}}};

const std::array<Preset, 3> kPresets = {{
    {"forest8", 8, kForest8},
    {"forest10", 10, kForest10},
    {"forest12", 12, kForest12},
}};

}  // namespace

std::span<const Preset> presets() { return kPresets; }

const Preset* find_preset(std::string_view name) {
  for (const Preset& p : kPresets)
    if (p.name == name) return &p;
  return nullptr;
}

std::optional<Configuration> find_configuration(const Preset& preset, int pois) {
  for (const Configuration& c : preset.configurations)
    if (c.pois == pois) return c;
  return std::nullopt;
}

std::string preset_names() {
  std::string out;
  for (std::size_t i = 0; i < kPresets.size(); ++i)
    out += std::string(i == 0 ? "" : i + 1 == kPresets.size() ? " or " : ", ") + std::string(kPresets[i].name);
  return out;
}

std::string preset_poi_counts(const Preset& preset) {
  std::string out;
  for (const Configuration& c : preset.configurations) out += (out.empty() ? "" : ", ") + std::to_string(c.pois);
  return out;
}

}  // namespace farlab
