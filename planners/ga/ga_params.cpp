#include "planners/ga/ga_params.h"

namespace farlab {

const ParameterSchema<GaParams>& ga_parameters() {
  using P = GaParams;
  static const ParameterSchema<GaParams> schema(with_reward_weights<GaParams>({
      {"generations", "generations when the budget names none", &P::generations, 1, 100000000},
      {"population", "genomes per generation", &P::population, 2, 1000000},
      {"genome_length", "actions per genome; 0: twice the steps a full battery allows", &P::genome_length, 0, 1000000},
      {"tournament_size", "genomes per tournament", &P::tournament_size, 1, 1000},
      {"crossover_rate", "chance of two-point crossover per pair of parents", &P::crossover_rate, 0, 1},
      {"mutation_rate", "chance per gene of being redrawn", &P::mutation_rate, 0, 1},
      {"elites", "fittest genomes kept unchanged", &P::elites, 0, 1000000},
      {"patience", "stop after this many generations without a better best fitness", &P::patience, 1, 100000000},
      {"mask_actions", "decoding skips genes naming a move off the field, into fire or obstacles, L off base",
       &P::mask_actions},
      {"threads", "fitness evaluation threads; 0: every core", &P::threads, 0, 1024},
      {"fresh_fire",
       "on a dynamic field each generation is evaluated on another realisation of the fire, drawn from the "
       "planner's seed (SPEC section 11); false: the field's own",
       &P::fresh_fire},
  }));
  return schema;
}

std::vector<PlannerPreset> ga_presets() {
  // paper: the paper gives only the fitness (its reward) and the stopping rule; its GA flies raw
  // action genes, collisions and all.
  return {{"tuned",
           "adds to Sec. IV-D a decoding that skips genes that cannot help where they fall (the mask); act replays "
           "the fittest flight evolved, resuming it where it can off it; a genome that ends in the air goes the "
           "shortest way home, and a state off the flight with no step to resume from flies to the nearest waiting "
           "PoI on a static field, home on spreading fire",
           {}},
          {"paper",
           "Sec. IV-D's fitness (the episode's reward) and stopping rule on raw action genes, collisions and all; "
           "act replays the fittest flight, the shortest way home off it",
           {{"mask_actions", false}}}};
}

}  // namespace farlab
