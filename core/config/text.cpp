// text.cpp — string helpers for the properties parser and the validator.
#include "config/text.h"

#include "swarmsim/config.h"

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
  if (text.find('#') != std::string_view::npos) return false;
  if (findControlByte(text) != std::string_view::npos) return false;
  return trim(text).size() == text.size();
}

size_t findControlByte(std::string_view text) {
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t') || c == 0x7F) return i;
  }
  return std::string_view::npos;
}

std::string lowerCase(std::string_view text) {
  std::string lower(text);
  for (char& c : lower) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return lower;
}

}  // namespace swarmsim::config_text

namespace swarmsim {

std::string escapeText(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7F) {
      out += ch;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xF];
    }
  }
  return out;
}

std::string quoteText(std::string_view text) {
  // a long text is cut: its start and its length say which it is
  constexpr size_t kShown = 200;
  std::string quoted(1, '\'');
  quoted.append(escapeText(text.substr(0, kShown))).push_back('\'');
  if (text.size() > kShown) quoted.append("... (" + std::to_string(text.size()) + " bytes)");
  return quoted;
}

}  // namespace swarmsim
