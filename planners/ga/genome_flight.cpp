#include "planners/ga/genome_flight.h"

namespace farlab {

namespace {

// Flies a genome, calling on_step(state before, action) for every step taken.
template <typename OnStep>
double fly(const GenomeDecoder& d, std::span<const Gene> genes, OnStep on_step) {
  const Field& f = *d.field;
  EpisodeState s = start_episode(f);
  const Present now(f, s);
  double reward = 0;
  const auto take = [&](Action a) {
    on_step(s, a);
    reward += d.weights->of(step(f, s, a));
  };
  for (std::size_t g = 0; g < genes.size() && !s.done(); ++g) {
    const auto a = static_cast<Action>(genes[g]);
    if ((d.mask->bits(now) >> static_cast<int>(a)) & 1u) take(a);
  }
  while (!s.done()) take(d.home->act(now));
  return reward;
}

}  // namespace

double genome_fitness(const GenomeDecoder& decoder, std::span<const Gene> genes) {
  return fly(decoder, genes, [](const EpisodeState&, Action) {});
}

GenomeFlight genome_flight(const GenomeDecoder& decoder, std::span<const Gene> genes) {
  GenomeFlight out;
  out.reward = fly(decoder, genes, [&](const EpisodeState& s, Action a) {
    out.states.push_back(s);
    out.actions.push_back(a);
  });
  return out;
}

}  // namespace farlab
