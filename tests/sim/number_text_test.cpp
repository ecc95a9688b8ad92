#include "sim/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace farlab {
namespace {

constexpr IntegerRange<std::uint64_t> kAny64{};
constexpr IntegerRange<int> kWidths{64, 8192};

TEST(NumberText, IntegersInDecimalAndInRange) {
  EXPECT_EQ(read_number("18446744073709551615", kAny64), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(read_number("010", kAny64), 10u);  // decimal, never octal
  EXPECT_EQ(read_number("64", kWidths), 64);
  EXPECT_EQ(read_number("8192", kWidths), 8192);
  EXPECT_EQ(read_number("-5", IntegerRange<int>{}), -5);
  for (const char* bad : {"-1", "1.5", "18446744073709551616", "1e3", "0x10", "+1", " 1", "1 ", "abc", "", "nan"})
    EXPECT_EQ(read_number(bad, kAny64), std::nullopt) << bad;
  for (const char* bad : {"63", "8193", "99999999999999999999"})
    EXPECT_EQ(read_number(bad, kWidths), std::nullopt) << bad;
}

TEST(NumberText, RealsFiniteAndInRange) {
  EXPECT_EQ(read_number("0.3", RealRange{0, 1}), 0.3);
  EXPECT_EQ(read_number("1e-2", RealRange{0, 1}), 0.01);
  const auto zero = read_number("-0", RealRange{0, 1});
  ASSERT_TRUE(zero.has_value());
  EXPECT_FALSE(std::signbit(*zero));
  EXPECT_EQ(read_number("1e300", RealRange{0}), 1e300);
  for (const char* bad : {"-0.1", "1.5", "nan", "inf", "-inf", "1e999", "abc", "", "0.5 "})
    EXPECT_EQ(read_number(bad, RealRange{0, 1}), std::nullopt) << bad;
  EXPECT_EQ(read_number("0", RealRange{.min = 0, .above = true}), std::nullopt);
  EXPECT_EQ(read_number("1e-9", RealRange{.min = 0, .above = true}), 1e-9);
}

TEST(NumberText, WhatARangeAccepts) {
  EXPECT_EQ(accepted_numbers(kAny64), "an integer from 0 to 2^64-1");
  EXPECT_EQ(accepted_numbers(IntegerRange<int>{1}), "an integer from 1 to 2^31-1");
  EXPECT_EQ(accepted_numbers(IntegerRange<int>{}), "an integer from -2^31 to 2^31-1");
  EXPECT_EQ(accepted_numbers(kWidths), "an integer from 64 to 8192");
  EXPECT_EQ(accepted_numbers(RealRange{0.1, 240}), "a number from 0.1 to 240");
  EXPECT_EQ(accepted_numbers(RealRange{0}), "a finite number, 0 or more");
  EXPECT_EQ(accepted_numbers(RealRange{.min = 0, .above = true}), "a finite number greater than 0");
  EXPECT_EQ(range_text(kAny64), "0..2^64-1");
  EXPECT_EQ(range_text(RealRange{0, 1}), "0..1");
  EXPECT_EQ(range_text(RealRange{0}), ">=0");
  EXPECT_EQ(range_text(RealRange{.min = 0, .above = true}), ">0");
}

}  // namespace
}  // namespace farlab
