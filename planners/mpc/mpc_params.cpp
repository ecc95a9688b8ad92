#include "planners/mpc/mpc_params.h"

#include "planners/oracle/timed_route.h"

namespace farlab {

const ParameterSchema<MpcParams>& mpc_parameters() {
  using P = MpcParams;
  static const ParameterSchema<MpcParams> schema{
      {"members", "forecast members drawn at each decision", &P::members, 1, 100000},
      {"risk", "plan moves on the fire by which at least this share of the members burn each cell", &P::risk, 0, 1},
      {"poi_risk", "count a PoI lost by the tick at least this share of the members burn its cell", &P::poi_risk, 0,
       1},
      {"priority_first", "every HR before any MR before any LR", &P::priority_first},
      {"exact_limit", "exact search up to this many PoIs, heuristic beyond", &P::exact_limit, 0, kMaxTimedExactPois},
  };
  return schema;
}

std::vector<PlannerPreset> mpc_presets() { return {{"chance", {}}, {"cautious", {{"poi_risk", 0.01}}}}; }

}  // namespace farlab
