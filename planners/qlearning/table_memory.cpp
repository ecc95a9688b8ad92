#include "planners/qlearning/table_memory.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "planners/qlearning/q_table.h"

namespace farlab {

double q_table_state_bound(const Field& f, int episodes, int steps_per_time) {
  const Params& p = f.params();
  // Every step costs at least E_base, and the episode ends once the battery is spent.
  double steps = std::floor(p.CE / p.E_base) + 1;
  if (p.max_steps) steps = std::min<double>(steps, *p.max_steps);
  int cells = 0;
  for (int i = 0; i < f.cell_count(); ++i) cells += !f.closed()[i];
  const double ticks = steps_per_time > 0 ? std::floor(steps / steps_per_time) + 1 : 1;
  const double space = cells * std::ldexp(1.0, f.poi_count()) * ticks;
  return std::min(space, static_cast<double>(episodes) * (steps + 1));
}

double q_table_bytes_per_state() {
  // absl's flat_hash_map keeps its load at most 7/8 and doubles: about 0.6 full on average.
  const double slot = (sizeof(std::pair<const QState, int>) + 1) / 0.6;
  return sizeof(QRow) + sizeof(QState) + kActionCount * sizeof(std::int32_t) + slot;
}

double available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0;
  while (meminfo >> key >> kib) {
    if (key == "MemAvailable:") return kib * 1024;
    meminfo.ignore(64, '\n');
  }
  return static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

void check_q_table_fits(const Field& f, int episodes, int steps_per_time) {
  const double states = q_table_state_bound(f, episodes, steps_per_time);
  const double bytes = states * q_table_bytes_per_state(), available = available_memory_bytes();
  if (bytes <= available) return;
  throw std::invalid_argument(fmt::format(
      "qlearning: its Q-table could grow to {:.3g} states ({:.1f} GB) in {} episodes on this {}x{} field with {} "
      "PoIs, more than the {:.1f} GB of memory available; train fewer episodes, or use oracle, ga, ddqn or a2c",
      states, bytes / 1e9, episodes, f.width(), f.height(), f.poi_count(), available / 1e9));
}

}  // namespace farlab
