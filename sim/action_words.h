#pragma once

#include "sim/cell.h"

namespace farlab {

// The action as a word, for text meant for people: north, east, south, west, land.
const char* action_word(Action action);

}  // namespace farlab
