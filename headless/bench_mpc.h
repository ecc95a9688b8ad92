#pragma once

namespace farlab::headless {

// One decision of mpc from the start of forest12's row of 32 PoIs on the spreading fire of
// issue 22's grid (a tick every 5 steps, p_burn 0.3, wind to SE at 5 m/s): the window flies it
// live when a decision takes under 50 ms; and a whole flight there, with its slowest decision.
void register_mpc_benchmarks();

}  // namespace farlab::headless
