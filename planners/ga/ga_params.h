#pragma once

#include <vector>

#include "planners/parameter_schema.h"
#include "planners/reward_weights.h"

namespace farlab {

// The GA planner's knobs. Defaults are the `tuned` preset; `paper` flies raw genes
// (docs/ddqn_a2c_ga.md).
struct GaParams : RewardWeights {
  int generations = 2000;       // generations when the budget names none
  int population = 200;         // genomes per generation
  int genome_length = 0;        // genes (actions) per genome; 0: twice the steps a full battery allows
  int tournament_size = 3;      // genomes drawn per tournament; the fittest is a parent
  double crossover_rate = 0.9;  // chance that two parents are recombined (two-point) rather than copied
  double mutation_rate = 0.01;  // chance per gene of being redrawn
  int elites = 2;               // fittest genomes copied unchanged into the next generation
  int patience = 200;           // stop after this many generations without a better best fitness
  bool mask_actions = true;     // decoding skips genes that cannot help there (see GenomeDecoder)
  int threads = 0;              // fitness evaluation threads; 0: every core (results do not depend on it)
  bool fresh_fire = true;       // on a dynamic field each generation is evaluated on another realisation of the fire
};

// The GA parameters by name, with their ranges and docs.
const ParameterSchema<GaParams>& ga_parameters();
// tuned (the default) and paper.
std::vector<PlannerPreset> ga_presets();

}  // namespace farlab
