#pragma once

#include <memory>

#include "experiment/field_cache.h"
#include "experiment/job.h"
#include "experiment/result_record.h"
#include "planners/front/field_front.h"
#include "planners/front/flight_placement.h"
#include "sim/episode_record.h"

namespace farlab::experiment {

// The exact fronts of an experiment's static fields, each computed once in this process (like the
// ceilings): every job of a field places its flight on the same front. The first job to ask
// computes it; the others of that field wait for it, on any thread.
class FrontCache {
 public:
  // The front of the job's field; none on a dynamic field or one with more than kMaxFrontPois
  // PoIs that a landing flight can reach (the front is exact or absent).
  std::shared_ptr<const FieldFront> of(const JobSpec& job, const Field& field);

 private:
  FieldCache<std::shared_ptr<const FieldFront>> cache_;
};

// Where a flight stands on its field's front, as a result line records it.
FrontPlace front_place(const FieldFront& front, const EpisodeRecord& flight);

}  // namespace farlab::experiment
