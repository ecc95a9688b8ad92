#pragma once

namespace farlab::headless {

// The generalist's whole flight on the hardest Forest12 row (64 PoIs; issue 24's target: within
// 20 ms): made (the plan from the start, with the shipped model read beforehand) and flown, with
// the beam of its default preset and of one.
void register_generalist_benchmarks();

}  // namespace farlab::headless
