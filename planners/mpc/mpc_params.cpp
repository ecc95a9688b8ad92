#include "planners/mpc/mpc_params.h"

#include "planners/oracle/timed_route.h"

namespace farlab {

const ParameterSchema<MpcParams>& mpc_parameters() {
  using P = MpcParams;
  static const ParameterSchema<MpcParams> schema{
      {"members", "forecast members drawn at each decision", &P::members, 1, 100000},
      {"risk", "the share of the members in which a move may close the way home", &P::risk, 0, 1},
      {"route_risk", "the share of the members in which the route chosen may fail to land", &P::route_risk, 0, 1},
      {"route_members", "candidate routes planned on the fires of this many members", &P::route_members, 0, 100000},
      {"priority_first", "every HR before any MR before any LR", &P::priority_first},
      {"exact_limit", "exact search up to this many PoIs, heuristic beyond", &P::exact_limit, 0, kMaxTimedExactPois},
  };
  return schema;
}

std::vector<PlannerPreset> mpc_presets() {
  return {{"average",
           "not a learner: at every step the route that does best over forecast members, routes planned on 12 "
           "members, the median and the chance-constrained fire",
           {}},
          {"chance",
           "not a learner: average, with only the median and chance-constrained routes as candidates",
           {{"route_members", 0}}},
          {"bold",
           "not a learner: average, a move or route allowed to fail in a fifth of the members",
           {{"risk", 0.2}, {"route_risk", 0.2}}}};
}

}  // namespace farlab
