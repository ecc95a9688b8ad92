#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "planners/planner.h"

namespace farlab {

// Makes a planner for a field with its parameters set to a named preset.
using PlannerFactory = std::function<std::unique_ptr<Planner>(std::shared_ptr<const Field> field, std::uint64_t seed,
                                                              std::string_view preset)>;

// What the window's algorithm menu and --planner NAME know of a planner.
struct PlannerInfo {
  std::string name;
  std::string description;
  std::vector<std::string> presets;  // the first is the default
  PlannerFactory make;
};

// Planners by name, filled explicitly by register_builtin_planners rather than by static
// self-registration, which a linker may silently drop from a static library.
class PlannerRegistry {
 public:
  void add(PlannerInfo info);
  const PlannerInfo* find(std::string_view name) const;
  std::span<const PlannerInfo> all() const { return planners_; }

  // Makes the named planner with a preset (empty: its default); throws std::invalid_argument
  // naming an unknown planner or preset and listing the known ones.
  std::unique_ptr<Planner> make(std::string_view name, std::shared_ptr<const Field> field, std::uint64_t seed,
                                std::string_view preset = {}) const;

 private:
  std::vector<PlannerInfo> planners_;
};

// qlearning and oracle (and every other planner the library holds).
void register_builtin_planners(PlannerRegistry& registry);

}  // namespace farlab
