#pragma once

#include <cmath>

namespace farlab::nn {

// The squared TD error of Eq. 18, e^2.
inline float squared_loss(float error) { return error * error; }
inline float squared_loss_derivative(float error) { return 2.0f * error; }

// The Huber loss (Huber 1964): e^2 / 2 within `delta`, linear beyond, so that a large TD error
// moves the network by a bounded step. delta <= 0 falls back to the squared loss of Eq. 18.
inline float huber_loss(float error, float delta) {
  if (delta <= 0) return squared_loss(error);
  const float a = std::abs(error);
  return a <= delta ? 0.5f * error * error : delta * (a - 0.5f * delta);
}
inline float huber_loss_derivative(float error, float delta) {
  if (delta <= 0) return squared_loss_derivative(error);
  return error > delta ? delta : error < -delta ? -delta : error;
}

}  // namespace farlab::nn
