#include "planners/oracle/oracle_params.h"

#include "planners/oracle/exact_route.h"
#include "planners/oracle/subset_routes.h"

namespace farlab {

const ParameterSchema<OracleParams>& oracle_parameters() {
  using P = OracleParams;
  static const ParameterSchema<OracleParams> schema{
      {"priority_first", "every HR before any MR before any LR", &P::priority_first},
      {"best_return",
       "the landing flight of the largest return (Eqs. 10-14) instead of the most PoIs, then the fewest steps "
       "(static fields; on a spreading fire the timed routes are planned as without)",
       &P::best_return},
      {"exact_limit", "exact search up to this many PoIs (at most 16 on a dynamic field), heuristic beyond",
       &P::exact_limit, 0, kMaxExactPois},
      {"restarts",
       "perturbations the heuristic tries beyond exact_limit (static fields; with best_return a tenth of them "
       "perturb the route of the return)",
       &P::restarts, 0, 1000000},
      {"fleet_exact_limit",
       "on a fleet (SPEC section 10), the exact split of the PoIs among the UAVs up to this many PoIs (static fields), "
       "a local search beyond",
       &P::fleet_exact_limit, 0, kMaxSubsetPois},
      {"forecast", "on a dynamic field, plan with the fire's realisation (else the fire of the moment)", &P::forecast},
      {"replan", "on a dynamic field, plan again at every fire tick", &P::replan},
  };
  return schema;
}

std::vector<PlannerPreset> oracle_presets() {
  // On a static field priority and replan plan once, as there is no tick: priority is the
  // static risk-first route and replan the best route.
  return {{"best",
           "not a learner: a route search with full knowledge of the field, the most PoIs that still land, least "
           "energy (the ceiling)",
           {}},
          // The exact search of the return keeps many routes per state: 16 PoIs take a fraction
          // of a second, 20 some fifteen seconds (docs/planners.md).
          {"return",
           "not a learner: the landing flight of the largest return (the paper's reward), searched exactly up to 16 "
           "PoIs",
           {{"best_return", true}, {"exact_limit", 16}}},
          {"priority",
           "not a learner: every HR PoI, then every MR, then every LR, planned again at every fire tick on the fire "
           "of the moment",
           {{"priority_first", true}, {"forecast", false}, {"replan", true}}},
          {"replan",
           "not a learner: the best route planned again at every fire tick on the fire of the moment",
           {{"forecast", false}, {"replan", true}}}};
}

}  // namespace farlab
