// value_text.cpp — strict parsing of integers, reals and booleans from properties values.
#include "config/value_text.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "swarmsim/output.h"

namespace swarmsim::value_text {

namespace {
// drops a leading '+' when a digit or '.' follows (from_chars does not accept '+')
std::string_view withoutPlus(std::string_view text) {
  if (text.size() >= 2 && text[0] == '+' &&
      (std::isdigit(static_cast<unsigned char>(text[1])) || text[1] == '.')) {
    return text.substr(1);
  }
  return text;
}

// a double parsed from the whole text (may be inf/nan/out of range: the caller decides)
std::optional<double> parseWholeDouble(std::string_view text) {
  text = withoutPlus(text);
  if (text.empty()) return std::nullopt;
  // from_chars would read "inf" and "nan"; only digits, '.', exponents and a sign are numbers
  for (char c : text) {
    const bool numeric = std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' ||
                         c == 'E' || c == '+' || c == '-';
    if (!numeric) return std::nullopt;
  }
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (end != text.data() + text.size()) return std::nullopt;
  if (error == std::errc::result_out_of_range) return HUGE_VAL;  // reported as not finite
  if (error != std::errc()) return std::nullopt;
  return value;
}

// a number in scientific notation, [+-]digits[.digits](e|E)[+-]digits, read exactly: its value
// must be a whole number (no digit is lost to a double's rounding)
IntResult parseScientificInt(std::string_view text) {
  const IntResult notAnInteger{IntStatus::NotAnInteger, 0};
  bool negative = false;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) {
    negative = text[0] == '-';
    text.remove_prefix(1);
  }
  const size_t e = text.find_first_of("eE");
  if (e == std::string_view::npos) return notAnInteger;
  const std::string_view mantissa = text.substr(0, e);
  std::string_view exponentText = text.substr(e + 1);
  if (!exponentText.empty() && exponentText[0] == '+') exponentText.remove_prefix(1);
  // the mantissa's digits, and how many of them follow the point
  const size_t point = mantissa.find('.');
  const std::string_view whole = mantissa.substr(0, point);
  const std::string_view fraction =
      point == std::string_view::npos ? std::string_view() : mantissa.substr(point + 1);
  if (whole.empty() && fraction.empty()) return notAnInteger;
  const auto allDigits = [](std::string_view part) {
    for (char c : part) {
      if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    }
    return true;
  };
  if (!allDigits(whole) || !allDigits(fraction)) return notAnInteger;
  if (exponentText.empty() || !(allDigits(exponentText) || (exponentText[0] == '-' &&
                                                            exponentText.size() > 1 &&
                                                            allDigits(exponentText.substr(1))))) {
    return notAnInteger;
  }
  std::string digits(whole);
  digits.append(fraction);
  digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size()));
  if (digits.empty()) return {IntStatus::Ok, 0};  // zero, whatever the exponent
  // the value is DIGITS x 10^SCALE
  int64_t exponent = 0;
  const auto [stop, error] =
      std::from_chars(exponentText.data(), exponentText.data() + exponentText.size(), exponent);
  if (error != std::errc() || stop != exponentText.data() + exponentText.size()) {
    // an exponent beyond int64: a huge value, or a fraction of a nonzero number
    return exponentText[0] == '-' ? notAnInteger : IntResult{IntStatus::OutOfRange, 0};
  }
  const int64_t scale = exponent - static_cast<int64_t>(fraction.size());
  if (scale < 0) {
    // the last -SCALE digits are the fraction: all zeros, or not an integer
    const auto dropped = static_cast<uint64_t>(-scale);
    if (dropped >= digits.size()) return notAnInteger;
    if (digits.find_first_not_of('0', digits.size() - dropped) != std::string::npos) {
      return notAnInteger;
    }
    digits.resize(digits.size() - dropped);
  } else {
    if (static_cast<uint64_t>(scale) + digits.size() > 19) return {IntStatus::OutOfRange, 0};
    digits.append(static_cast<size_t>(scale), '0');
  }
  if (negative) digits.insert(0, 1, '-');
  int64_t value = 0;
  const auto [end, status] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (status != std::errc() || end != digits.data() + digits.size()) {
    return {IntStatus::OutOfRange, 0};
  }
  return {IntStatus::Ok, value};
}
}  // namespace

IntResult parseInt(std::string_view text) {
  const std::string_view digits = withoutPlus(text);
  // plain decimal integers first
  int64_t value = 0;
  const char* const end = digits.data() + digits.size();
  const auto [stop, error] = std::from_chars(digits.data(), end, value);
  if (!digits.empty() && stop == end) {
    if (error == std::errc::result_out_of_range) return {IntStatus::OutOfRange, 0};
    if (error == std::errc()) return {IntStatus::Ok, value};
  }
  // then scientific notation with a whole-number value, read exactly
  return parseScientificInt(text);
}

std::optional<double> parseReal(std::string_view text) {
  const std::optional<double> value = parseWholeDouble(text);
  if (!value || !std::isfinite(*value)) return std::nullopt;
  return value;
}

std::optional<bool> parseBool(std::string_view text) {
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  return std::nullopt;
}

std::string formatBound(double bound) {
  if (std::isinf(bound)) return bound > 0 ? "inf" : "-inf";
  // "1e+12" reads better as "1e12", and "1e-05" as "1e-5"
  std::string text = formatNumber(bound);
  const size_t e = text.find('e');
  if (e == std::string::npos) return text;
  size_t digits = e + 1;
  if (text[digits] == '+') {
    text.erase(digits, 1);
  } else if (text[digits] == '-') {
    ++digits;
  }
  while (digits + 1 < text.size() && text[digits] == '0') text.erase(digits, 1);
  return text;
}

std::string formatRange(double min, double max) {
  std::string text("[");
  text.append(formatBound(min)).append(", ").append(formatBound(max)).append("]");
  return text;
}

}  // namespace swarmsim::value_text
