#pragma once

#include <optional>
#include <string>

namespace farlab {

// The environment's parameters (SPEC section 2). Defaults marked [chosen] in SPEC.
struct Params {
  double d_high = 1.5;    // Eq. 3: HR when the distance to the nearest fire is at most this
  double d_mod = 3.0;     // Eq. 3: MR when above d_high and at most this
  double G = 4.0;         // Eq. 12: collision penalty constant
  double E_base = 0.055;  // Eq. 7: energy of one flight step (Matrice 200)
  double alpha = 0.011;   // Eq. 7: extra energy of a PoI visit
  double beta = 0.055;    // Eq. 7: extra energy of a collision
  double CE = 10.0;       // Eq. 6: initial battery
  int nlr_floor = 0;      // Eq. 13: N_LR is raised to at least this
  bool terminate_on_collision = false;
  std::optional<int> max_steps;  // step cap; none beyond the battery by default

  friend bool operator==(const Params&, const Params&) = default;
};

// A parameter that is out of range, named as in the scenario file.
struct ParamProblem {
  std::string field;    // e.g. "CE"
  std::string message;  // e.g. "must be greater than 0"
};

// The first out-of-range or non-finite parameter, if any.
std::optional<ParamProblem> find_param_problem(const Params& params);

}  // namespace farlab
