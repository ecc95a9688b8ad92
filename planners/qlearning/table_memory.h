#pragma once

#include "sim/field.h"

namespace farlab {

// The most states a Q-table can hold after `episodes` episodes on the field: every step of every
// episode a new state, but never more than the field's (cell, visited set) pairs, times the times
// an episode can reach when the state holds steps / `steps_per_time` (the fire tick: every).
double q_table_state_bound(const Field& field, int episodes, int steps_per_time = 0);

// Bytes one state takes in a QTable: its values, its key twice (map and list), its successors and a hash slot.
double q_table_bytes_per_state();

// Memory the process may still take: MemAvailable of /proc/meminfo, else all physical memory.
double available_memory_bytes();

// Throws std::invalid_argument, one line, before any training when the Q-table could grow past
// the memory available, instead of failing hours later.
void check_q_table_fits(const Field& field, int episodes, int steps_per_time);

}  // namespace farlab
