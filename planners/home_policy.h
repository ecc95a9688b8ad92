#pragma once

#include <vector>

#include "planners/action_mask.h"
#include "sim/present.h"

namespace farlab {

// A safe default flight for states the evolved flight never reached (and for a genome that
// runs out of genes in the air): step into a waiting PoI next door if there is one, else take a
// shortest fire- and obstacle-free path home, and land on the base. On a dynamic field it keeps
// out of the fire of the moment, taking the shortest way round when the fire cuts the usual one.
class HomePolicy {
 public:
  explicit HomePolicy(const FieldDefinition& field);

  // The action in the present.
  Action act(const Present& now) const;
  // Steps from a cell to the base avoiding fire and obstacles; -1 if cut off.
  int steps_home(int cell) const { return home_[cell]; }

 private:
  const FieldDefinition* field_;
  std::vector<int> home_;
};

}  // namespace farlab
