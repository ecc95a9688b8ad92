#pragma once

#include <string_view>

namespace farlab {

// What the oracle's flight is best at, for every place that shows its return beside another
// planner's: the ceiling of coverage and energy, not of the return, which Eq. 13 can make larger
// for a longer flight that visits HR PoIs first (until the best-return preset of SPEC section 12).
inline constexpr std::string_view kOracleObjective =
    "the oracle maximises the PoIs rescued with the UAV home, then the fewest steps; not the return";

}  // namespace farlab
