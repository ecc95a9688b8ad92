#include "sim/number_text.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace farlab {

namespace {

// A type's extremes as powers of two: "2^64-1" reads better than 18446744073709551615.
template <typename Int>
std::string bound_text(Int v) {
  constexpr int digits = std::numeric_limits<Int>::digits;
  if (v == std::numeric_limits<Int>::max()) return fmt::format("2^{}-1", digits);
  if (std::numeric_limits<Int>::is_signed && v == std::numeric_limits<Int>::min()) return fmt::format("-2^{}", digits);
  return fmt::format("{}", v);
}

bool has_min(const RealRange& r) { return r.min > std::numeric_limits<double>::lowest(); }
bool has_max(const RealRange& r) { return r.max < std::numeric_limits<double>::max(); }

}  // namespace

template <typename Int>
std::optional<Int> read_number(std::string_view text, IntegerRange<Int> range) {
  Int v = 0;
  const char* end = text.data() + text.size();
  const auto [at, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || at != end || v < range.min || v > range.max) return std::nullopt;
  return v;
}

std::optional<double> read_number(std::string_view text, RealRange range) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [at, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || at != end || !std::isfinite(v)) return std::nullopt;
  if ((range.above ? v <= range.min : v < range.min) || v > range.max) return std::nullopt;
  return v + 0.0;  // -0 + 0 is +0: a file or a name never shows "-0"
}

template <typename Int>
std::string accepted_numbers(IntegerRange<Int> range) {
  return fmt::format("an integer from {} to {}", bound_text(range.min), bound_text(range.max));
}

std::string accepted_numbers(RealRange range) {
  if (has_min(range) && has_max(range) && !range.above)
    return fmt::format("a number from {} to {}", range.min, range.max);
  std::string text = "a finite number";
  if (has_min(range))
    text += range.above ? fmt::format(" greater than {}", range.min) : fmt::format(", {} or more", range.min);
  if (has_max(range)) text += fmt::format("{} at most {}", has_min(range) ? "," : "", range.max);
  return text;
}

template <typename Int>
std::string range_text(IntegerRange<Int> range) {
  return fmt::format("{}..{}", bound_text(range.min), bound_text(range.max));
}

std::string range_text(RealRange range) {
  if (has_min(range) && has_max(range) && !range.above) return fmt::format("{}..{}", range.min, range.max);
  std::string text;
  if (has_min(range)) text = fmt::format("{}{}", range.above ? ">" : ">=", range.min);
  if (has_max(range)) text += fmt::format("{}<={}", text.empty() ? "" : " ", range.max);
  return text;
}

template std::optional<int> read_number(std::string_view, IntegerRange<int>);
template std::optional<std::uint64_t> read_number(std::string_view, IntegerRange<std::uint64_t>);
template std::string accepted_numbers(IntegerRange<int>);
template std::string accepted_numbers(IntegerRange<std::uint64_t>);
template std::string range_text(IntegerRange<int>);
template std::string range_text(IntegerRange<std::uint64_t>);

}  // namespace farlab
