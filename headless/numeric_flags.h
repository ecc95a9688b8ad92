#pragma once

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "headless/command.h"
#include "sim/number_text.h"
#include "sim/scenario.h"

namespace farlab::headless {

// Numbers several subcommands ask for, with the same bounds everywhere: every 64-bit seed; as
// many PoIs as a visited set holds; fires or obstacles up to the largest field's cells; a
// picture's sides in pixels.
inline constexpr IntegerRange<std::uint64_t> kSeeds{};
inline constexpr IntegerRange<int> kPoiCounts{0, kMaxPois};
inline constexpr int kLargestFieldCells = kMaxFieldSide * kMaxFieldSide;
inline constexpr IntegerRange<int> kCellCounts{0, kLargestFieldCells};
inline constexpr IntegerRange<int> kImageSides{64, 8192};

namespace number_flag {

// Where a flag's numbers go: a number, an optional one, or a list of them (split at commas).
template <typename T>
struct Target {
  using Number = T;
  static constexpr bool many = false;
  static void store(T& target, std::vector<Number> numbers) { target = numbers.back(); }
};
template <typename T>
struct Target<std::optional<T>> : Target<T> {
  static void store(std::optional<T>& target, std::vector<T> numbers) { target = numbers.back(); }
};
template <typename T>
struct Target<std::vector<T>> {
  using Number = T;
  static constexpr bool many = true;
  static void store(std::vector<T>& target, std::vector<T> numbers) { target = std::move(numbers); }
};

// "INT" or "NUMBER" and the range, as --help shows the flag's value.
template <typename Range>
std::string type_name(const Range& range) {
  return fmt::format("{} {}", std::is_same_v<Range, RealRange> ? "NUMBER" : "INT", range_text(range));
}

}  // namespace number_flag

// Adds a flag (one name, "--seed") whose value, or each value of a list, must be a number of
// `range`; `target` is a number, an optional one or a vector of them. Anything else, negative
// where the range is not, fractional for an integer, beyond the type, not a number, NaN,
// infinite or empty, is refused while the command line is parsed, before any work, with
// UsageError's one line naming the flag and what it accepts:
// "--seed: must be an integer from 0 to 2^64-1". The number is read once, by read_number, and
// not again by CLI11 (which reads 010 as octal 8 and -1 as 2^64-1 for an unsigned seed).
template <typename T, typename Range>
CLI::Option* add_number_flag(CLI::App& command, const std::string& name, T& target, const std::string& help,
                             Range range) {
  using Target = number_flag::Target<T>;
  using Number = typename Target::Number;
  static_assert(std::is_same_v<decltype(read_number("", range)), std::optional<Number>>,
                "the range must be of the target's number type");
  CLI::Option* option = command.add_option(
      name,
      [&target, name, range](const CLI::results_t& words) {
        std::vector<Number> numbers;
        for (const std::string& word : words) {
          const std::optional<Number> number = read_number(word, range);
          if (!number) throw UsageError(fmt::format("{}: must be {}", name, accepted_numbers(range)));
          numbers.push_back(*number);
        }
        Target::store(target, std::move(numbers));
        return true;
      },
      help);
  option->type_name(number_flag::type_name(range));
  if constexpr (Target::many) option->expected(1, -1)->allow_extra_args()->delimiter(',');
  return option;
}

}  // namespace farlab::headless
