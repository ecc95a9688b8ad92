#pragma once

namespace farlab {

// The largest forecast a user may ask for (SPEC section 11): one bound for farlab-headless's
// --members and --ticks, farlab.forecast and the window.
inline constexpr int kMostForecastMembers = 10000;
inline constexpr int kMostForecastTicks = 1000;

}  // namespace farlab
