#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace farlab {

// Breadth-first flight distances (4-connected steps) from `start` over a width x height grid
// in row-major cell order, never entering a blocked cell; -1 where unreachable.
// `out` is resized and reused so repeated searches do not allocate.
void grid_distances(int width, int height, std::span<const std::uint8_t> blocked, int start, std::vector<int>& out);
// The same from the nearest of several cells (multi-source); every cell -1 when `starts` is empty.
void grid_distances(int width, int height, std::span<const std::uint8_t> blocked, std::span<const int> starts,
                    std::vector<int>& out);

}  // namespace farlab
