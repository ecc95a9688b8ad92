#pragma once

#include <string_view>

#include "experiment/field_cache.h"
#include "experiment/job.h"
#include "experiment/result_record.h"
#include "planners/registry.h"

namespace farlab::experiment {

// The planner whose default preset plans with the fire's realisation: its flight is the clairvoyant ceiling.
inline constexpr std::string_view kCeilingPlanner = "oracle";

// Whether this planner and preset is the ceiling (the oracle's default preset; its others plan without a forecast).
bool is_ceiling(const PlannerRegistry& registry, std::string_view planner, std::string_view preset);

// SPEC section 11: on each of the field's first `count` unseen realisations, the oracle's default
// preset made on that realisation (so it plans with it), seeded with `seed`, planned and flown there
// (its fleet episode with `fleet`, SPEC section 10). Exact only when every flight is (the timed
// search is exact up to 16 PoIs, without fleeing PoIs; a fleet of more than one never is, until
// the oracle plans fleets).
Ceiling fly_ceiling(const Field& field, int count, const PlannerRegistry& registry, std::uint64_t seed,
                    bool fleet = false);

// The ceilings of an experiment's fields, each computed once in this process: every job of a field
// (planner, preset, seed of a field's fire) compares its unseen flights with the same realisations.
class CeilingCache {
 public:
  // The ceiling of the job's field on its job.unseen realisations.
  Ceiling of(const JobSpec& job, const Field& field, const PlannerRegistry& registry);

 private:
  FieldCache<Ceiling> cache_;
};

}  // namespace farlab::experiment
