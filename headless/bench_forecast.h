#pragma once

namespace farlab::headless {

// Forecasts (SPEC section 11) of 1000 members over 30 ticks on forest12's densest row with
// spreading fire, with and without fleeing PoIs.
void register_forecast_benchmarks();

}  // namespace farlab::headless
