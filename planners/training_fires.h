#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/field.h"

namespace farlab {

// The realisations of the fire a planner trains on, drawn in one place for every planner (SPEC
// section 11: a planner trains on realisations it draws itself, never on those it is judged on).
// Training episode k, counted from 0 (TrainingRecord::episode - 1; a GA generation is an
// episode), flies fire_realisation(field, training_fire_seed(seed, k)); with a pool of n, the
// (k mod n)-th of those, each compiled once. Without fresh fires, or on a static field, every
// episode flies the field itself.
class TrainingFires {
 public:
  TrainingFires(std::shared_ptr<const Field> field, std::uint64_t seed, bool fresh, int pool = 0);

  std::shared_ptr<const Field> of_episode(std::uint64_t episode);

 private:
  std::shared_ptr<const Field> field_;
  std::uint64_t seed_;
  bool fresh_;
  std::vector<std::shared_ptr<const Field>> pool_;  // with a pool: the realisations compiled so far
};

}  // namespace farlab
