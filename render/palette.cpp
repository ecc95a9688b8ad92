#include "render/palette.h"

#include <algorithm>
#include <cmath>

namespace farlab::render {

Rgb mix(Rgb a, Rgb b, float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  Rgb out = 0;
  for (int shift = 16; shift >= 0; shift -= 8) {
    const float ca = static_cast<float>((a >> shift) & 0xFF), cb = static_cast<float>((b >> shift) & 0xFF);
    out |= static_cast<Rgb>(std::lround(ca + (cb - ca) * t)) << shift;
  }
  return out;
}

}  // namespace farlab::render
