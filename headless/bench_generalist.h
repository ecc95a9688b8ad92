#pragma once

namespace farlab::headless {

// The generalist's whole flight (issue 24's target: within 20 ms on Forest12 with 64 PoIs), made
// (the plan from the start, the shipped model read beforehand) and flown, on the seed-1 field of
// every Table IV row with its default beam, and on the hardest Forest10 and Forest12 rows also wide and greedy.
void register_generalist_benchmarks();

}  // namespace farlab::headless
