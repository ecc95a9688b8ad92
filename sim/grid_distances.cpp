#include "sim/grid_distances.h"

namespace farlab {

void grid_distances(int width, int height, std::span<const std::uint8_t> blocked, int start, std::vector<int>& out) {
  grid_distances(width, height, blocked, std::span<const int>(&start, 1), out);
}

void grid_distances(int width, int height, std::span<const std::uint8_t> blocked, std::span<const int> starts,
                    std::vector<int>& out) {
  const int n = width * height;
  out.assign(n, -1);
  // The distance array doubles as the visited mark; `queue` is the cells in BFS order.
  thread_local std::vector<int> queue;
  queue.resize(n);
  int head = 0, tail = 0;
  for (int start : starts) {
    if (out[start] == 0) continue;
    out[start] = 0;
    queue[tail++] = start;
  }
  while (head < tail) {
    const int c = queue[head++];
    const int x = c % width, y = c / width;
    const int next[4] = {y > 0 ? c - width : -1, x + 1 < width ? c + 1 : -1, y + 1 < height ? c + width : -1,
                         x > 0 ? c - 1 : -1};
    for (int to : next) {
      if (to < 0 || blocked[to] || out[to] >= 0) continue;
      out[to] = out[c] + 1;
      queue[tail++] = to;
    }
  }
}

}  // namespace farlab
