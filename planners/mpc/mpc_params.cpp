#include "planners/mpc/mpc_params.h"

#include "planners/oracle/timed_route.h"

namespace farlab {

const ParameterSchema<MpcParams>& mpc_parameters() {
  using P = MpcParams;
  static const ParameterSchema<MpcParams> schema{
      {"members", "forecast members drawn at each decision", &P::members, 1, 100000},
      {"risk", "keep a way home on the fire by which at least this share of the members burn each cell", &P::risk, 0,
       1},
      {"route_risk", "plan the route on the fire by which at least this share of the members burn each cell",
       &P::route_risk, 0, 1},
      {"priority_first", "every HR before any MR before any LR", &P::priority_first},
      {"exact_limit", "exact search up to this many PoIs, heuristic beyond", &P::exact_limit, 0, kMaxTimedExactPois},
  };
  return schema;
}

std::vector<PlannerPreset> mpc_presets() {
  return {{"chance", {}}, {"split", {{"route_risk", 0.5}}}, {"bold", {{"risk", 0.2}, {"route_risk", 0.5}}}};
}

}  // namespace farlab
