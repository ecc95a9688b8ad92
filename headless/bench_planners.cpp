#include "headless/bench_planners.h"

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <memory>

#include "headless/bench_fields.h"
#include "planners/a2c/a2c_planner.h"
#include "planners/ddqn/double_q_learner.h"
#include "planners/ga/ga_planner.h"
#include "planners/ga/genome_flight.h"
#include "planners/registry.h"
#include "sim/generation.h"
#include "sim/observation.h"

namespace farlab::headless {

namespace {

// Transitions of uniformly random masked flights, as the first DDQN episodes store them.
void fill_memory(const std::shared_ptr<const Field>& field, const ActionMask& mask, DoubleQLearner& learner, int count,
                 Rng& rng) {
  EpisodeState s = start_episode(*field);
  for (int i = 0; i < count; ++i) {
    const EpisodeState before = s;
    const Action a = random_allowed_action(mask, s.cell, rng);
    const StepResult r = step(*field, s, a);
    learner.remember(
        {field, before, s, a, static_cast<float>(r.reward), r.done(), static_cast<float>(DdqnParams{}.gamma)});
    if (s.done()) s = start_episode(*field);
  }
}

// Double-DQN gradient steps (Eqs. 16-19) on a full memory of 5000 at the tuned network size.
void ddqn_updates(benchmark::State& bench, int batch) {
  const auto field = forest8_field();
  DdqnParams p;
  p.batch_size = batch;
  const ActionMask mask(*field, true);
  const NetworkInput input(*field, {.distances = p.distance_features});
  Rng rng(1);
  DoubleQLearner learner(input, mask, p, rng);
  fill_memory(field, mask, learner, p.memory_capacity, rng);
  for (auto _ : bench) benchmark::DoNotOptimize(learner.update(0.5, rng));
  bench.counters["updates/s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
  bench.SetLabel(fmt::format("network {}-{}-{}-{}", input.size(), p.hidden_units, p.hidden_units, kActionCount));
}

// One forward and one backward pass of a batch of observations through the tuned Q-network.
void mlp_forward_backward(benchmark::State& bench, int batch) {
  const auto field = forest8_field();
  const int d = observation_size(*field);
  nn::Mlp mlp(q_network_sizes(NetworkInput(*field, {}), 2, 64));
  Rng rng(2);
  mlp.initialize(rng);
  nn::Matrix input(batch, d), grad(batch, kActionCount);
  const ActionMask mask(*field, true);
  EpisodeState s = start_episode(*field);
  for (int i = 0; i < batch; ++i) {
    write_observation(Present(*field, s), std::span<float>(input.data() + i * d, static_cast<std::size_t>(d)));
    step(*field, s, random_allowed_action(mask, s.cell, rng));
    if (s.done()) s = start_episode(*field);
  }
  grad.setConstant(0.01f);
  nn::MlpWorkspace ws;
  nn::Vector gradient;
  for (auto _ : bench) {
    benchmark::DoNotOptimize(mlp.forward(input, ws).data());
    mlp.backward(ws, grad, gradient);
    benchmark::DoNotOptimize(gradient.data());
  }
  bench.counters["samples/s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()) * batch, benchmark::Counter::kIsRate);
}

// A2C training (tuned preset) on forest8: environment steps per second, learning included.
void a2c_steps(benchmark::State& bench) {
  A2cPlanner planner(forest8_field(), builtin_values("a2c", "tuned"), 3);
  const long before = planner.environment_steps();
  for (auto _ : bench) planner.train({16, 0}, {}, {});
  bench.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(planner.environment_steps() - before), benchmark::Counter::kIsRate);
}

// Fitness evaluations on forest8, one thread, of the population a tuned GA has after 100
// generations (random genomes mostly land at once and would flatter the rate).
void ga_fitness(benchmark::State& bench) {
  const auto field = forest8_field();
  PlannerValues values = builtin_values("ga", "tuned");
  values.set("threads", "1");
  values.set("patience", "1000000");
  GaPlanner ga(field, values, 4);
  ga.train({100, 0}, {}, {});
  const nlohmann::json saved = ga.save();
  std::vector<std::vector<Gene>> population;
  for (const nlohmann::json& text : saved.at("population")) {
    std::vector<Gene>& genes = population.emplace_back();
    for (char c : text.get<std::string>()) genes.push_back(static_cast<Gene>(*action_from_letter({&c, 1})));
  }
  const ActionMask mask(*field, true);
  const HomePolicy home(*field);
  const RewardWeights paper;
  const GenomeDecoder decoder{field.get(), &mask, &home, &paper};
  std::size_t i = 0;
  long steps = 0;
  for (auto _ : bench) {
    benchmark::DoNotOptimize(genome_fitness(decoder, population[i]));
    i = (i + 1) % population.size();
  }
  for (const auto& g : population) steps += static_cast<long>(genome_flight(decoder, g).actions.size());
  bench.counters["evaluations/s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
  bench.counters["steps/evaluation"] = static_cast<double>(steps) / static_cast<double>(population.size());
}

// A full prioritized replay memory with spread-out priorities.
PrioritizedReplay full_replay(int capacity, Rng& rng) {
  PrioritizedReplay replay(capacity, 0.6, 0.01);
  for (int i = 0; i < capacity; ++i) replay.update(replay.add(), 10 * rng.uniform());
  return replay;
}

void sum_tree_sample(benchmark::State& bench, int capacity, int count) {
  Rng rng(5);
  const PrioritizedReplay replay = full_replay(capacity, rng);
  std::vector<int> slots(static_cast<std::size_t>(count));
  std::vector<float> weights(static_cast<std::size_t>(count));
  for (auto _ : bench) {
    replay.sample(0.5, rng, slots, weights);
    benchmark::DoNotOptimize(slots.data());
  }
}

void sum_tree_update(benchmark::State& bench, int capacity) {
  Rng rng(6);
  PrioritizedReplay replay = full_replay(capacity, rng);
  std::vector<int> slots(512);
  for (int& s : slots) s = static_cast<int>(rng.below(static_cast<std::uint64_t>(capacity)));
  for (auto _ : bench)
    for (int s : slots) replay.update(s, 10 * rng.uniform());
  benchmark::DoNotOptimize(replay.priority(0));
}

}  // namespace

PlannerValues builtin_values(std::string_view planner, std::string_view preset) {
  static const PlannerRegistry registry = [] {
    PlannerRegistry made;
    register_builtin_planners(made);
    return made;
  }();
  return registry.at(planner).values(preset);
}

void register_ddqn_a2c_ga_benchmarks() {
  for (int batch : {64, 512})
    benchmark::RegisterBenchmark(fmt::format("ddqn_update/forest8/batch:{}", batch).c_str(), ddqn_updates, batch);
  for (int batch : {1, 64, 512})
    benchmark::RegisterBenchmark(fmt::format("mlp_forward_backward/forest8/batch:{}", batch).c_str(),
                                 mlp_forward_backward, batch);
  benchmark::RegisterBenchmark("a2c_training_steps/forest8", a2c_steps)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ga_fitness/forest8", ga_fitness);
  for (int capacity : {5000, 100000}) {
    for (int count : {32, 512})
      benchmark::RegisterBenchmark(fmt::format("sum_tree_sample{}/{}", count, capacity).c_str(), sum_tree_sample,
                                   capacity, count);
    benchmark::RegisterBenchmark(fmt::format("sum_tree_update512/{}", capacity).c_str(), sum_tree_update, capacity);
  }
}

}  // namespace farlab::headless
