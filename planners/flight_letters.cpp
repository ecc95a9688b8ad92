#include "planners/flight_letters.h"

#include <fmt/format.h>

#include <stdexcept>

namespace farlab {

nlohmann::json flight_letters(std::span<const Action> actions) {
  nlohmann::json letters = nlohmann::json::array();
  for (Action a : actions) letters.push_back(std::string(1, action_letter(a)));
  return letters;
}

std::vector<Action> flight_of(const nlohmann::json& letters, std::string_view planner) {
  if (!letters.is_array())
    throw std::invalid_argument(fmt::format("{}: the saved flight is not a list of letters", planner));
  std::vector<Action> actions;
  for (const auto& letter : letters) {
    const auto a = letter.is_string() ? action_from_letter(letter.get<std::string>()) : std::nullopt;
    if (!a)
      throw std::invalid_argument(
          fmt::format("{}: the saved flight holds something other than N, E, S, W or L", planner));
    actions.push_back(*a);
  }
  return actions;
}

}  // namespace farlab
