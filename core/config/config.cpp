// config.cpp — the validated configuration: typed getters and writing it back as properties.
#include <cmath>
#include <stdexcept>

#include "config/value_text.h"
#include "swarmsim/config.h"
#include "swarmsim/output.h"

namespace swarmsim {

const Config::Item& Config::item(std::string_view key, const char* wanted) const {
  // asking for a key that was never declared, or as another type, is a bug in the caller
  const auto found = items.find(key);
  if (found == items.end()) {
    const std::string as = *wanted ? std::string(" (read as ") + wanted + ")" : "";
    throw std::logic_error("config: key '" + std::string(key) + "'" + as +
                           " is not in the configuration");
  }
  return found->second;
}

namespace {
[[noreturn]] void wrongType(std::string_view key, ValueType actual, const char* wanted) {
  throw std::logic_error("config: key '" + std::string(key) + "' is a " + valueTypeName(actual) +
                         " key, read as " + wanted);
}
}  // namespace

int64_t Config::getInt(std::string_view key) const {
  const Item& found = item(key, "int");
  if (found.type != ValueType::Int) wrongType(key, found.type, "int");
  return std::get<int64_t>(found.value);
}

double Config::getReal(std::string_view key) const {
  const Item& found = item(key, "real");
  if (found.type == ValueType::Int) return static_cast<double>(std::get<int64_t>(found.value));
  if (found.type != ValueType::Real) wrongType(key, found.type, "real");
  return std::get<double>(found.value);
}

bool Config::getBool(std::string_view key) const {
  const Item& found = item(key, "bool");
  if (found.type != ValueType::Bool) wrongType(key, found.type, "bool");
  return std::get<bool>(found.value);
}

const std::string& Config::getString(std::string_view key) const {
  const Item& found = item(key, "string");
  const bool textual = found.type == ValueType::String || found.type == ValueType::Choice ||
                       found.type == ValueType::Path;
  if (!textual) wrongType(key, found.type, "string");
  return std::get<std::string>(found.value);
}

std::filesystem::path Config::getPath(std::string_view key) const {
  const Item& found = item(key, "path");
  if (found.type != ValueType::Path) wrongType(key, found.type, "path");
  return std::get<std::string>(found.value);
}

bool Config::has(std::string_view key) const {
  return items.count(key) != 0;
}

const SourceLocation& Config::where(std::string_view key) const {
  return item(key, "").where;
}

std::string Config::text(std::string_view key) const {
  const Item& found = item(key, "");
  switch (found.type) {
    case ValueType::Int:
      return std::to_string(std::get<int64_t>(found.value));
    case ValueType::Real:
      return formatNumber(std::get<double>(found.value));
    case ValueType::Bool:
      return std::get<bool>(found.value) ? "true" : "false";
    case ValueType::String:
    case ValueType::Choice:
    case ValueType::Path:
      return std::get<std::string>(found.value);
  }
  return "";
}

namespace {
// "(int, default 1000, range [1, 1e12])"
std::string declSummary(const KeyDecl& decl) {
  std::string summary = std::string("(") + valueTypeName(decl.type) + ", ";
  if (!decl.defaultText) {
    summary += "required";
  } else if (decl.defaultText->empty()) {
    summary += "default \"\"";
  } else {
    summary += "default " + *decl.defaultText;
  }
  const bool ranged = decl.type == ValueType::Int || decl.type == ValueType::Real;
  if (ranged && (!std::isinf(decl.min) || !std::isinf(decl.max))) {
    summary += ", range " + value_text::formatRange(decl.min, decl.max);
  }
  if (decl.type == ValueType::Choice) {
    summary += ", one of:";
    for (size_t i = 0; i < decl.choices.size(); ++i) {
      summary += (i ? ", " : " ") + decl.choices[i];
    }
  }
  return summary + ")";
}
}  // namespace

std::string Config::toProperties(const Schema& schema) const {
  // a doc comment, then the value, for every key in schema order; where a value came from
  // (when not the default) closes the comment
  std::string out = "# swarmsim configuration, fully resolved (defaults, files, --set)\n";
  for (const KeyDecl& decl : schema.keys()) {
    const Item& found = item(decl.name, "");
    out += "# " + decl.doc + (decl.doc.empty() ? "" : " ") + declSummary(decl);
    if (!found.where.file.empty()) out += " [set at " + found.where.str() + "]";
    out += "\n" + decl.name + " = " + text(decl.name) + "\n";
  }
  return out;
}

}  // namespace swarmsim
