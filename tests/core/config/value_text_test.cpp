// value_text_test.cpp — strict integers, reals and booleans; range bounds as text.
#include "config/value_text.h"

#include <gtest/gtest.h>

#include <limits>

namespace swarmsim::value_text {
namespace {

TEST(ParseInt, PlainIntegers) {
  EXPECT_EQ(parseInt("0").value, 0);
  EXPECT_EQ(parseInt("42").value, 42);
  EXPECT_EQ(parseInt("-17").value, -17);
  EXPECT_EQ(parseInt("+8").value, 8);
  EXPECT_EQ(parseInt("007").value, 7);
  EXPECT_EQ(parseInt("9223372036854775807").value, std::numeric_limits<int64_t>::max());
  EXPECT_EQ(parseInt("-9223372036854775808").value, std::numeric_limits<int64_t>::min());
  EXPECT_EQ(parseInt("42").status, IntStatus::Ok);
}

TEST(ParseInt, ScientificNotationWithAWholeValue) {
  EXPECT_EQ(parseInt("1e3").value, 1000);
  EXPECT_EQ(parseInt("2.5e3").value, 2500);
  EXPECT_EQ(parseInt("1E6").value, 1000000);
  EXPECT_EQ(parseInt("-3e2").value, -300);
  EXPECT_EQ(parseInt("1e12").status, IntStatus::Ok);
}

TEST(ParseInt, NotIntegers) {
  for (const char* text : {"", "abc", "1.5", "1.0", "12abc", " 1", "1 ", "0x10", "1.5e0", "e3",
                           "--1", "+", "+-1", "1e", "nan", "inf"}) {
    EXPECT_EQ(parseInt(text).status, IntStatus::NotAnInteger) << text;
  }
}

TEST(ParseInt, TooLarge) {
  EXPECT_EQ(parseInt("9223372036854775808").status, IntStatus::OutOfRange);
  EXPECT_EQ(parseInt("1e19").status, IntStatus::OutOfRange);
  EXPECT_EQ(parseInt("1e400").status, IntStatus::OutOfRange);
}

TEST(ParseReal, FullStringFiniteNumbers) {
  EXPECT_EQ(parseReal("0.5").value(), 0.5);
  EXPECT_EQ(parseReal("-2").value(), -2.0);
  EXPECT_EQ(parseReal("+.25").value(), 0.25);
  EXPECT_EQ(parseReal("1e-3").value(), 0.001);
  EXPECT_EQ(parseReal("3.").value(), 3.0);
}

TEST(ParseReal, Rejected) {
  for (const char* text : {"", "abc", "1.5x", "1,5", " 1", "inf", "-inf", "nan", "infinity",
                           "0x1p3", "1e999", ".", "+", "1e"}) {
    EXPECT_FALSE(parseReal(text).has_value()) << text;
  }
}

TEST(ParseBool, OnlyTrueFalseOneZero) {
  EXPECT_EQ(parseBool("true"), true);
  EXPECT_EQ(parseBool("1"), true);
  EXPECT_EQ(parseBool("false"), false);
  EXPECT_EQ(parseBool("0"), false);
  for (const char* text : {"", "True", "FALSE", "yes", "no", "on", "2", "yes2", "true "}) {
    EXPECT_FALSE(parseBool(text).has_value()) << text;
  }
}

TEST(FormatBound, ReadableBounds) {
  EXPECT_EQ(formatBound(1), "1");
  EXPECT_EQ(formatBound(0.5), "0.5");
  EXPECT_EQ(formatBound(1e12), "1e12");
  EXPECT_EQ(formatBound(-1e-5), "-1e-5");
  EXPECT_EQ(formatBound(1e9), "1e9");
  EXPECT_EQ(formatBound(1e100), "1e100");
  EXPECT_EQ(formatBound(1.5e-300), "1.5e-300");
  EXPECT_EQ(formatBound(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(formatBound(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(formatRange(1, 1e12), "[1, 1e12]");
}

}  // namespace
}  // namespace swarmsim::value_text
