#pragma once

#include <string_view>

#include "experiment/field_cache.h"
#include "experiment/job.h"
#include "experiment/result_record.h"
#include "planners/registry.h"

namespace farlab::experiment {

// The oracle's preset that flies the best return (SPEC section 12), the reference of every row's
// return beside the oracle's `best` (issue 26).
inline constexpr std::string_view kBestReturnPreset = "return";

// The best return's flight on a static field, planned with `seed`: its return, EC and whether it
// is proven. Needs no training: the oracle plans in one go.
BestReturn fly_best_return(const Field& field, const PlannerRegistry& registry, std::uint64_t seed);

// The best returns of an experiment's static fields, each computed once in this process.
class BestReturnCache {
 public:
  BestReturn of(const JobSpec& job, const Field& field, const PlannerRegistry& registry) {
    return cache_.of(field_key(job.id), [&] { return fly_best_return(field, registry, job.id.seed); });
  }

 private:
  FieldCache<BestReturn> cache_;
};

}  // namespace farlab::experiment
