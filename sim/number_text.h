#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace farlab {

// Whole numbers from min to max, inclusive: what a flag or a parameter accepts.
template <typename Int>
struct IntegerRange {
  Int min = std::numeric_limits<Int>::min();
  Int max = std::numeric_limits<Int>::max();
};

// Finite reals from min to max, inclusive; with `above`, min itself is left out (a time limit of
// 0 s would mean nothing).
struct RealRange {
  double min = std::numeric_limits<double>::lowest();
  double max = std::numeric_limits<double>::max();
  bool above = false;
};

// The number `text` spells in decimal, nothing before or after it, when it lies in `range`;
// none for anything else (a sign an unsigned type has not, a fraction, a value beyond the
// type, NaN, infinity, an empty text). Implemented for int and std::uint64_t.
template <typename Int>
std::optional<Int> read_number(std::string_view text, IntegerRange<Int> range);
// As above for a real; -0 reads as 0.
std::optional<double> read_number(std::string_view text, RealRange range);

// What a range accepts, to follow "must be": "an integer from 0 to 2^64-1", "a number from 0 to
// 1", "a finite number greater than 0".
template <typename Int>
std::string accepted_numbers(IntegerRange<Int> range);
std::string accepted_numbers(RealRange range);

// The range in short, for a flag's help: "0..2^64-1", "0..1", ">0", ">=0".
template <typename Int>
std::string range_text(IntegerRange<Int> range);
std::string range_text(RealRange range);

}  // namespace farlab
