// value_text.h — reading typed values from their text, strictly (internal).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace swarmsim::value_text {

enum class IntStatus { Ok, NotAnInteger, OutOfRange };

struct IntResult {
  IntStatus status = IntStatus::NotAnInteger;
  int64_t value = 0;
};

// an integer: [+-]digits, or a number in scientific notation whose value is a whole number
// ("1e6", "2.5e3"); "1.5", "1.0", "0x10", "12abc" and " 1" are not integers
IntResult parseInt(std::string_view text);

// a finite real number, the whole text: [+-]digits[.digits][e[+-]digits]; no hex, inf or nan
std::optional<double> parseReal(std::string_view text);

// exactly "true", "false", "1" or "0"
std::optional<bool> parseBool(std::string_view text);

// a range bound as text: "1", "0.5", "1e12", "inf", "-inf"
std::string formatBound(double bound);

// an inclusive range as text: "[1, 1e12]", "[0, inf]"
std::string formatRange(double min, double max);

}  // namespace swarmsim::value_text
