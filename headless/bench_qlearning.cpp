#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <optional>
#include <string>

#include "headless/bench_fields.h"
#include "headless/bench_planners.h"
#include "headless/bench_qlearning.h"
#include "planners/oracle/oracle_planner.h"
#include "planners/qlearning/qlearning_planner.h"
#include "sim/generation.h"

namespace farlab::headless {

namespace {

// Bellman updates (Eq. 15) per second of the tuned preset, exploration and replays included.
void qlearning_updates(benchmark::State& bench) {
  const auto field = forest8_field();
  long updates = 0;
  for (auto _ : bench) {
    QLearningPlanner q(field, builtin_values("qlearning", "tuned"), 1);
    q.train({20000, 0}, {}, {});
    updates += q.updates();
  }
  bench.counters["updates/s"] = benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}

// Environment steps per second with Eq. 15 after each, of the paper preset with alpha 0.5 over
// 100 000 episodes (issue 14's comparison; python/bench/qlearning_plain.py is the same in Python).
void qlearning_paper_steps(benchmark::State& bench) {
  const auto field = forest8_field();
  PlannerValues values = builtin_values("qlearning", "paper");
  values.set("learning_rate", "0.5");
  long steps = 0;
  std::optional<QLearningPlanner> q;
  for (auto _ : bench) {
    bench.PauseTiming();
    q.emplace(field, values, 1);  // the planner before goes outside the timing
    bench.ResumeTiming();
    q->train({100000, 0}, {}, {});
    bench.PauseTiming();
    for (const TrainingRecord& r : q->records()) steps += r.steps;
    bench.counters["states"] = q->table().size();
    bench.ResumeTiming();
  }
  bench.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

// One whole training of the tuned preset on forest8 with 16 PoIs, as `train` runs it.
void qlearning_train_forest8(benchmark::State& bench) {
  const auto field = forest8_field();
  for (auto _ : bench) {
    QLearningPlanner q(field, builtin_values("qlearning", "tuned"), 1);
    q.train({}, {}, {});
    bench.counters["states"] = q.table().size();
  }
}

// The exact oracle (Held-Karp over subsets) of `preset` on a 10x10 field with `pois` PoIs, 8 fires
// and 4 obstacles, exact_limit raised to `pois` if need be (best's default is 20, return's 16).
void oracle_exact_10x10(benchmark::State& bench, const char* preset, int pois) {
  GenerationRequest r;
  r.width = r.height = 10;
  r.counts = {pois, 8, 4};
  r.seed = 1;
  const auto field = std::make_shared<const Field>(generate_scenario(r));
  PlannerValues values = builtin_values("oracle", preset);
  values.set("exact_limit", std::to_string(pois));
  for (auto _ : bench) {
    OraclePlanner oracle(field, values, 1);
    oracle.train({}, {}, {});
    bench.counters["exact"] = oracle.exact();
  }
}

// The heuristic oracle of `preset` on the densest Table IV row.
void oracle_heuristic_forest12_64(benchmark::State& bench, const char* preset) {
  const auto field = std::make_shared<const Field>(generate_preset_scenario(*find_preset("forest12"), {64, 32, 16}, 1));
  for (auto _ : bench) {
    OraclePlanner oracle(field, builtin_values("oracle", preset), 1);
    oracle.train({}, {}, {});
  }
}

// The clairvoyant oracle on a spreading fire (every 10, p_burn 0.2, no wind) on forest12 with
// `pois` PoIs, 6 fires and 3 obstacles, seed 1: exact up to 16 candidates (12 PoIs), the heuristic
// beyond (24: with more fires most PoIs burn before the UAV can reach them, and the search is exact).
void oracle_dynamic_forest12(benchmark::State& bench, int pois) {
  Scenario s = generate_preset_scenario(*find_preset("forest12"), {pois, 6, 3}, 1);
  s.dynamics = Dynamics{.every = 10, .p_burn = 0.2, .seed = 1};
  const auto field = std::make_shared<const Field>(s);
  for (auto _ : bench) {
    OraclePlanner oracle(field, builtin_values("oracle", "best"), 1);
    oracle.train({}, {}, {});
    bench.counters["exact"] = oracle.exact();
  }
}

}  // namespace

void register_qlearning_and_oracle_benchmarks() {
  benchmark::RegisterBenchmark("oracle_exact/forest12-dynamic-12-6-3", oracle_dynamic_forest12, 12)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("oracle_heuristic/forest12-dynamic-24-6-3", oracle_dynamic_forest12, 24)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("oracle_exact/10x10-20-pois", oracle_exact_10x10, "best", 20)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("oracle_heuristic/forest12-64-32-16", oracle_heuristic_forest12_64, "best")
      ->Unit(benchmark::kMillisecond);
  for (int pois : {16, 20})
    benchmark::RegisterBenchmark(fmt::format("oracle_return_exact/10x10-{}-pois", pois).c_str(), oracle_exact_10x10,
                                 "return", pois)
        ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("oracle_return_heuristic/forest12-64-32-16", oracle_heuristic_forest12_64, "return")
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("qlearning_updates/forest8", qlearning_updates)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("qlearning_paper/forest8-alpha0.5-100k", qlearning_paper_steps)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
  benchmark::RegisterBenchmark("qlearning_train/forest8-16-8-4", qlearning_train_forest8)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
}

}  // namespace farlab::headless
