#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace farlab {

// A grid cell: x is the column (left to right), y the row (top to bottom).
struct Cell {
  int x = 0;
  int y = 0;
  friend constexpr bool operator==(Cell, Cell) = default;
  friend constexpr auto operator<=>(Cell, Cell) = default;
};

// "(x, y)", as messages write a cell.
std::string to_string(Cell cell);

// The UAV's actions (Sec. III-C): four flight directions and landing.
enum class Action : std::uint8_t { North, East, South, West, Land };

inline constexpr int kActionCount = 5;
inline constexpr std::array<Action, kActionCount> kAllActions = {Action::North, Action::East, Action::South,
                                                                 Action::West, Action::Land};

// Column and row offsets of each action; N is y - 1.
inline constexpr std::array<int, kActionCount> kActionDx = {0, 1, 0, -1, 0};
inline constexpr std::array<int, kActionCount> kActionDy = {-1, 0, 1, 0, 0};

// The one-letter name used in trajectory files: N, E, S, W, L.
char action_letter(Action action);
// The action a letter names, or nothing for any other text.
std::optional<Action> action_from_letter(std::string_view letter);

}  // namespace farlab
