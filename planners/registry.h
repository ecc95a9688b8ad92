#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "planners/parameter_spec.h"
#include "planners/planner.h"

namespace farlab {

// Makes a planner for a field from complete values of its kind and a seed.
using PlannerFactory = std::function<std::unique_ptr<Planner>(std::shared_ptr<const Field> field,
                                                              const PlannerValues& values, std::uint64_t seed)>;

// A planner kind, known without a planner: what the window's algorithm menu and --planner NAME
// know of it, its parameter spec and presets, and how to make one.
struct PlannerInfo {
  std::string name;
  std::string description;
  std::shared_ptr<const ParameterSpecs> parameters;
  std::vector<PlannerPreset> presets;  // the first is the default
  PlannerFactory make_planner;
  // Plans any field as it is made, training nothing on it (the generalist): the window flies it
  // on the field as soon as it is chosen and again after every edit, with no Train to press.
  bool plans_at_once = false;

  // The values of a preset (empty: the default); throws std::invalid_argument naming an unknown
  // preset and listing the known ones.
  PlannerValues values(std::string_view preset = {}) const;
  // A planner of this kind; throws std::invalid_argument for values of another kind.
  std::unique_ptr<Planner> make(std::shared_ptr<const Field> field, const PlannerValues& values,
                                std::uint64_t seed) const;
};

// Planners by name, filled explicitly by register_builtin_planners rather than by static
// self-registration, which a linker may silently drop from a static library.
class PlannerRegistry {
 public:
  // Throws std::invalid_argument for a kind whose parameters lack the shield's (shield_params.h).
  void add(PlannerInfo info);
  const PlannerInfo* find(std::string_view name) const;
  // The named planner kind; throws std::invalid_argument naming an unknown one and listing the known.
  const PlannerInfo& at(std::string_view name) const;
  std::span<const PlannerInfo> all() const { return planners_; }

  // The named planner with a preset's values (empty: its default); throws std::invalid_argument
  // naming an unknown planner or preset and listing the known ones.
  std::unique_ptr<Planner> make(std::string_view name, std::shared_ptr<const Field> field, std::uint64_t seed,
                                std::string_view preset = {}) const;
  // The planner of complete values (PlannerValues::planner() names it).
  std::unique_ptr<Planner> make(std::shared_ptr<const Field> field, const PlannerValues& values,
                                std::uint64_t seed) const;

 private:
  std::vector<PlannerInfo> planners_;
};

// qlearning, ddqn, a2c, ga, oracle, mpc and generalist.
void register_builtin_planners(PlannerRegistry& registry);

}  // namespace farlab
