#pragma once

namespace farlab::headless {

// Q-learning's update rate and one tuned training on forest8; the oracle's exact search at
// 20 PoIs and its heuristic on forest12.
void register_qlearning_and_oracle_benchmarks();

}  // namespace farlab::headless
