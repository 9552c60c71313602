// value_text.cpp — strict parsing of integers, reals and booleans from properties values.
#include "config/value_text.h"

#include <cctype>
#include <charconv>
#include <cmath>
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
  // then scientific notation with a whole-number value
  if (text.find_first_of("eE") == std::string_view::npos) return {IntStatus::NotAnInteger, 0};
  const std::optional<double> real = parseWholeDouble(text);
  if (!real) return {IntStatus::NotAnInteger, 0};
  if (!std::isfinite(*real)) return {IntStatus::OutOfRange, 0};
  if (*real != std::floor(*real)) return {IntStatus::NotAnInteger, 0};
  // every double in [-2^63, 2^63) is a whole number that fits an int64 exactly
  if (*real < -9223372036854775808.0 || *real >= 9223372036854775808.0) {
    return {IntStatus::OutOfRange, 0};
  }
  return {IntStatus::Ok, static_cast<int64_t>(*real)};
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
