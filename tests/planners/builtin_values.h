#pragma once

#include <string_view>

#include "planners/registry.h"

namespace farlab::testing {

// The built-in planners, registered once for the tests.
inline const PlannerRegistry& builtin_registry() {
  static const PlannerRegistry registry = [] {
    PlannerRegistry made;
    register_builtin_planners(made);
    return made;
  }();
  return registry;
}

// The values of a built-in planner's preset (empty: its default).
inline PlannerValues values_of(std::string_view planner, std::string_view preset = {}) {
  return builtin_registry().at(planner).values(preset);
}

}  // namespace farlab::testing
