#pragma once

namespace farlab::headless {

// The way-home shield's cost per step (SPEC section 11) on Forest8 (16, 8, 4) with issue 22's fire.
void register_shield_benchmarks();

}  // namespace farlab::headless
