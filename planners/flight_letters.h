#pragma once

#include <nlohmann/json.hpp>

#include <span>
#include <string_view>
#include <vector>

#include "sim/cell.h"

namespace farlab {

// A flight as trajectory files write it: one letter per action.
nlohmann::json flight_letters(std::span<const Action> actions);
// The actions of flight_letters' JSON; throws std::invalid_argument, naming `planner`, on anything else.
std::vector<Action> flight_of(const nlohmann::json& letters, std::string_view planner);

}  // namespace farlab
