#pragma once

#include <vector>

#include "planners/action_mask.h"
#include "sim/episode.h"

namespace farlab {

// A safe default flight for states the evolved flight never reached (and for a genome that
// runs out of genes in the air): step into an unvisited PoI next door if there is one, else
// take a shortest fire- and obstacle-free path home, and land on the base.
class HomePolicy {
 public:
  explicit HomePolicy(const Field& field);

  Action act(const EpisodeState& state) const;
  // Steps from a cell to the base avoiding fire and obstacles; -1 if cut off.
  int steps_home(int cell) const { return home_[cell]; }

 private:
  const Field* field_;
  std::vector<int> home_;
};

}  // namespace farlab
