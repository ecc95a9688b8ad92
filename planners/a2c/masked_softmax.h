#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "planners/action_mask.h"
#include "sim/portable_math.h"

namespace farlab {

// The policy pi(a|s) of Eq. 20 from its logits: a softmax over the allowed actions only
// (masked actions get probability 0), with its log-probabilities and entropy.
struct MaskedSoftmax {
  std::array<float, kActionCount> probability{};
  std::array<float, kActionCount> log_probability{};  // -infinity where masked
  float entropy = 0;

  MaskedSoftmax(const float* logits, std::uint8_t allowed) {
    float top = -std::numeric_limits<float>::infinity();
    for (int a = 0; a < kActionCount; ++a)
      if ((allowed >> a) & 1u) top = std::max(top, logits[a]);
    float sum = 0;
    for (int a = 0; a < kActionCount; ++a)
      if ((allowed >> a) & 1u) sum += portable::exp(logits[a] - top);
    const float log_sum = portable::log(sum);
    for (int a = 0; a < kActionCount; ++a) {
      if ((allowed >> a) & 1u) {
        log_probability[a] = logits[a] - top - log_sum;
        probability[a] = portable::exp(log_probability[a]);
        entropy -= probability[a] * log_probability[a];
      } else {
        log_probability[a] = -std::numeric_limits<float>::infinity();
      }
    }
  }
};

}  // namespace farlab
