#pragma once

#include "planners/planner.h"

namespace farlab {

// Adds one step's outcome to an episode's training record: steps, collisions, the reward and
// the Eq. 10 component it belongs to.
inline void record_step(TrainingRecord& record, const StepResult& r) {
  ++record.steps;
  record.collisions += r.event == StepEvent::Collision;
  record.reward += r.reward;
  record.reward_parts.add(r);
}

}  // namespace farlab
