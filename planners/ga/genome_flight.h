#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "planners/action_mask.h"
#include "planners/home_policy.h"
#include "planners/reward_weights.h"
#include "sim/episode.h"

namespace farlab {

// A genome: one action per gene, flown in order from the base.
using Gene = std::uint8_t;

// How genes become a flight on `field` (or a realisation of its fire): with the mask, a gene
// naming an action that cannot help there (on a dynamic field: a move into the fire of the
// moment too) is skipped (no step is flown), so a gene keeps its meaning (N is north) wherever it lands;
// without it every gene is one step, collisions and hovering included. A genome that runs out
// of genes in the air finishes with the home policy.
struct GenomeDecoder {
  const Field* field;
  const ActionMask* mask;
  const HomePolicy* home;
  const RewardWeights* weights;  // of the reward the fitness sums
};

// The fitness of a genome: the total reward of its episode (Sec. IV-D), under the decoder's weights.
// Allocation-free on a static field; safe to call from several threads at once.
double genome_fitness(const GenomeDecoder& decoder, std::span<const Gene> genes);

// The flight a genome decodes to: the actions and the state before each.
struct GenomeFlight {
  std::vector<Action> actions;
  std::vector<EpisodeState> states;
  double reward = 0;
};
GenomeFlight genome_flight(const GenomeDecoder& decoder, std::span<const Gene> genes);

}  // namespace farlab
