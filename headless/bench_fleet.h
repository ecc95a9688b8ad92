#pragma once

namespace farlab::headless {

// A fleet's joint steps (SPEC section 10) on Forest12, counted in UAV steps per second.
void register_fleet_benchmarks();

}  // namespace farlab::headless
