#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace farlab::headless {

// After CLI11 refused `program`'s command line: when a word in it is no subcommand, or no flag
// of the subcommand chosen, the one line that says so and names the nearest known name if one
// is near ("--scenaro: train has no such flag; did you mean --scenario?"); none when every
// word was known (the refusal was of something else). Subcommands that pass their words on
// (bench) are left to what they pass them to.
std::optional<std::string> unknown_name_message(const CLI::App& program);

}  // namespace farlab::headless
