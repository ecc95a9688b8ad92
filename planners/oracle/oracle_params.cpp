#include "planners/oracle/oracle_params.h"

#include "planners/oracle/exact_route.h"

namespace farlab {

const ParameterSchema<OracleParams>& oracle_parameters() {
  using P = OracleParams;
  static const ParameterSchema<OracleParams> schema{
      {"priority_first", "every HR before any MR before any LR", &P::priority_first},
      {"exact_limit", "exact search up to this many PoIs, heuristic beyond", &P::exact_limit, 0, kMaxExactPois},
      {"restarts", "perturbations the heuristic tries beyond exact_limit", &P::restarts, 0, 1000000},
  };
  return schema;
}

std::vector<PlannerPreset> oracle_presets() { return {{"best", {}}, {"priority", {{"priority_first", true}}}}; }

}  // namespace farlab
