#include "sim/params.h"

#include <cmath>

namespace farlab {

std::optional<ParamProblem> find_param_problem(const Params& p) {
  const struct {
    const char* name;
    double value;
  } reals[] = {{"d_high", p.d_high}, {"d_mod", p.d_mod}, {"G", p.G},  {"E_base", p.E_base},
               {"alpha", p.alpha},   {"beta", p.beta},   {"CE", p.CE}};
  for (const auto& r : reals)
    if (!std::isfinite(r.value)) return ParamProblem{r.name, "must be a finite number"};
  if (p.CE <= 0) return ParamProblem{"CE", "must be greater than 0"};
  if (p.E_base <= 0) return ParamProblem{"E_base", "must be greater than 0"};
  if (p.alpha < 0) return ParamProblem{"alpha", "must not be negative"};
  if (p.beta < 0) return ParamProblem{"beta", "must not be negative"};
  if (p.G < 0) return ParamProblem{"G", "must not be negative"};
  if (p.d_high < 0) return ParamProblem{"d_high", "must not be negative"};
  if (p.d_mod < p.d_high) return ParamProblem{"d_mod", "must not be less than d_high"};
  if (p.nlr_floor < 0) return ParamProblem{"nlr_floor", "must not be negative"};
  if (p.max_steps && *p.max_steps < 1) return ParamProblem{"max_steps", "must be at least 1 (or null)"};
  return std::nullopt;
}

}  // namespace farlab
