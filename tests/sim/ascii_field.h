#pragma once

#include <string>
#include <vector>

#include "sim/scenario.h"

namespace farlab::testing {

// A scenario drawn as rows of text, top row first: 'B' base, 'F' fire, 'O' obstacle,
// 'P' PoI (numbered in row-major order), 'X' no-fly, '.' free.
inline Scenario ascii_field(const std::vector<std::string>& rows, Params params = {}) {
  Scenario s;
  s.name = "ascii";
  s.height = static_cast<int>(rows.size());
  s.width = static_cast<int>(rows.front().size());
  s.params = params;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) switch (rows[y][x]) {
        case 'B': s.base = {x, y}; break;
        case 'F': s.fires.push_back({x, y}); break;
        case 'O': s.obstacles.push_back({x, y}); break;
        case 'P': s.pois.push_back({x, y}); break;
        case 'X': s.no_fly.push_back({x, y}); break;
        default: break;
      }
  return s;
}

}  // namespace farlab::testing
