#pragma once

#include "planners/action_mask.h"
#include "planners/ga/ga_params.h"
#include "planners/ga/genome_flight.h"
#include "planners/home_policy.h"
#include "planners/nearest_poi_flight.h"
#include "planners/planner.h"
#include "planners/training_fires.h"

namespace farlab {

// The genetic algorithm benchmark (Sec. IV-D): a genome is an action sequence, its fitness the
// episode's total reward under the paper's reward function; tournament selection, two-point
// crossover, per-gene mutation and elitism; training stops when the best fitness has not
// improved for `patience` generations. Fitness evaluation runs on `threads` threads.
// act() replays the best genome's flight, resuming it where it can (planned_flight.h); off it,
// NearestPoiFlight on a static field, HomePolicy on a dynamic one (an adjacent unvisited PoI,
// else the shortest way home round the fire of the moment, then L). With fresh_fire each generation's fitness is its reward on a
// realisation of the fire of its own, and the best genome is the fittest of the last generation.
class GaPlanner final : public Planner {
 public:
  // `values` of ga_parameters().
  GaPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed);

  std::string_view name() const override { return "ga"; }
  // One record per generation: the episode of its fittest genome.
  void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) override;
  Action act(const Present& present) const override;
  CellOverlay inspect(const EpisodeState& state) const override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& saved) override;
  std::vector<std::string> extra_columns() const override { return {"best_fitness", "mean_fitness"}; }

  const GaParams& params() const { return params_; }
  // Whether the last train() ended because the best fitness stopped improving.
  bool converged() const { return converged_; }
  int genome_length() const;

 private:
  GenomeDecoder decoder() const { return {&field(), &mask_, &home_, &params_}; }
  std::span<const Gene> genome(const std::vector<Gene>& pool, int i) const;
  int tournament();
  void adopt_best(int i);

  GaParams params_;
  Rng rng_;
  HomePolicy home_;
  NearestPoiFlight off_plan_;
  ActionMask mask_;
  TrainingFires training_fires_;  // generation g is evaluated on training episode g's fire
  std::vector<Gene> population_;  // population x genome_length genes, genome after genome
  std::vector<double> fitness_;
  std::vector<Gene> best_;  // the fittest genome so far
  double best_fitness_;
  GenomeFlight best_flight_;
  int generations_done_ = 0;
  int stagnant_ = 0;
  bool converged_ = false;
};

}  // namespace farlab
