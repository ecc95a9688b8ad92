#pragma once

#include <string_view>

namespace farlab {

// What the oracle's flight is best at, for every place that shows its return beside another
// planner's: its `best` preset is the ceiling of coverage and energy, not of the return, which
// Eq. 13 can make larger for a longer flight that visits HR PoIs first; its `return` preset is
// the ceiling of the return (SPEC section 12).
inline constexpr std::string_view kOracleObjective =
    "the oracle (best) maximises the PoIs rescued with the UAV home, then the fewest steps, not the return; "
    "its preset `return` maximises the return";

}  // namespace farlab
