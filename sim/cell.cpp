#include "sim/cell.h"

#include <fmt/format.h>

namespace farlab {

namespace {
constexpr std::array<char, kActionCount> kLetters = {'N', 'E', 'S', 'W', 'L'};
}

std::string to_string(Cell c) { return fmt::format("({}, {})", c.x, c.y); }

char action_letter(Action action) { return kLetters[static_cast<int>(action)]; }

std::optional<Action> action_from_letter(std::string_view letter) {
  if (letter.size() != 1) return std::nullopt;
  for (int a = 0; a < kActionCount; ++a)
    if (kLetters[a] == letter[0]) return static_cast<Action>(a);
  return std::nullopt;
}

}  // namespace farlab
