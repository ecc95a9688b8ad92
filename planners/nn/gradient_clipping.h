#pragma once

#include "planners/nn/mlp.h"

namespace farlab::nn {

// Scales `gradient` down so that its Euclidean norm is at most `max_norm` (no limit when
// max_norm <= 0); returns the norm before clipping.
inline float clip_gradient_norm(Vector& gradient, float max_norm) {
  const float norm = gradient.norm();
  if (max_norm > 0 && norm > max_norm) gradient *= max_norm / norm;
  return norm;
}

}  // namespace farlab::nn
