#include "sim/action_words.h"

#include <array>

namespace farlab {

const char* action_word(Action action) {
  static constexpr std::array<const char*, kActionCount> kWords = {"north", "east", "south", "west", "land"};
  return kWords[static_cast<int>(action)];
}

}  // namespace farlab
