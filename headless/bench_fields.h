#pragma once

#include <memory>

#include "sim/field.h"
#include "sim/generation.h"
#include "sim/presets.h"

namespace farlab::headless {

// The benchmarks' field: the hardest forest8 row (16 PoIs, 8 fires, 4 obstacles), seed 1.
inline std::shared_ptr<const Field> forest8_field() {
  const Preset& p = *find_preset("forest8");
  return std::make_shared<const Field>(generate_preset_scenario(p, p.configurations.front(), 1));
}

}  // namespace farlab::headless
