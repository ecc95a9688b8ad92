#pragma once

#include <string_view>

#include "planners/parameter_spec.h"

namespace farlab::headless {

// The values of a built-in planner's preset, for benchmarks that make the planner class itself.
PlannerValues builtin_values(std::string_view planner, std::string_view preset);

// The paper's benchmark learners, on one core: DDQN gradient steps, the MLP's forward and
// backward passes, A2C environment steps with learning, GA fitness evaluations, and the
// prioritized replay's sum tree (sample of 32 and 512, update of 512, at capacities 5000 and
// 100000).
void register_ddqn_a2c_ga_benchmarks();

}  // namespace farlab::headless
