// text.cpp — string helpers for the properties parser and the validator.
#include "config/text.h"

namespace swarmsim::config_text {

namespace {
bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}
bool isLetter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
}  // namespace

std::string_view trim(std::string_view text) {
  size_t begin = 0;
  size_t end = text.size();
  while (begin < end && isSpace(text[begin])) ++begin;
  while (end > begin && isSpace(text[end - 1])) --end;
  return text.substr(begin, end - begin);
}

bool isKeyName(std::string_view text) {
  // a letter or '_' first, then letters, digits, '_' or '.'
  if (text.empty() || !isLetter(text[0])) return false;
  for (char c : text) {
    if (!isLetter(c) && !isDigit(c) && c != '.') return false;
  }
  return true;
}

bool isWritableValue(std::string_view text) {
  if (text.find_first_of("#\r\n") != std::string_view::npos) return false;
  return trim(text).size() == text.size();
}

std::string lowerCase(std::string_view text) {
  std::string lower(text);
  for (char& c : lower) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return lower;
}

}  // namespace swarmsim::config_text
