#pragma once

namespace farlab::headless {

// The exact front (SPEC section 12) of 16-PoI fields: Forest10 (16, 8, 4) and Forest12 (16, 8, 0).
void register_front_benchmarks();

}  // namespace farlab::headless
