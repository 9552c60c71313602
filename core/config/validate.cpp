// validate.cpp — checking raw entries against the schema and turning them into typed values.
#include <cmath>
#include <exception>
#include <system_error>

#include "config/text.h"
#include "config/value_text.h"
#include "swarmsim/config.h"

namespace swarmsim {

namespace fs = std::filesystem;

namespace {

// what a value of this declaration must be, after "is not"
std::string expectation(const KeyDecl& decl) {
  switch (decl.type) {
    case ValueType::Int:
      return "an integer";
    case ValueType::Real:
      return "a finite real number";
    case ValueType::Bool:
      return "a boolean (true/false or 1/0)";
    case ValueType::Choice: {
      std::string list = "one of: ";
      for (size_t i = 0; i < decl.choices.size(); ++i) {
        list += (i ? ", " : "") + decl.choices[i];
      }
      return list;
    }
    case ValueType::String:
      return "a string";
    case ValueType::Path:
      return "a file path";
  }
  return "valid";
}

// the type and range part of checkValue: "" or what is wrong
std::string checkTypeAndRange(const KeyDecl& decl, const std::string& text) {
  const std::string quoted = "value " + quoteText(text);
  // an empty path means "no file" (an optional image); other types need a value
  if (text.empty() && decl.type != ValueType::String && decl.type != ValueType::Path) {
    return "value is empty; expected " + expectation(decl);
  }
  const std::string outOfRange =
      quoted + " is out of range " + value_text::formatRange(decl.min, decl.max);
  switch (decl.type) {
    case ValueType::Int: {
      const value_text::IntResult parsed = value_text::parseInt(text);
      if (parsed.status == value_text::IntStatus::NotAnInteger) {
        return quoted + " is not " + expectation(decl);
      }
      if (parsed.status == value_text::IntStatus::OutOfRange) return outOfRange;
      const auto value = static_cast<double>(parsed.value);
      if (value < decl.min || value > decl.max) return outOfRange;
      return "";
    }
    case ValueType::Real: {
      const std::optional<double> value = value_text::parseReal(text);
      if (!value) return quoted + " is not " + expectation(decl);
      if (*value < decl.min || *value > decl.max) return outOfRange;
      return "";
    }
    case ValueType::Bool:
      return value_text::parseBool(text) ? "" : quoted + " is not " + expectation(decl);
    case ValueType::Choice:
      for (const std::string& choice : decl.choices) {
        if (text == choice) return "";
      }
      return quoted + " is not " + expectation(decl);
    case ValueType::String:
    case ValueType::Path:
      return "";
  }
  return "";
}

// a relative path from a file is relative to that file's folder; from --set or a default, to
// the current directory. The result is absolute and normalised.
std::string resolvePath(const std::string& text, const SourceLocation& where) {
  if (text.empty()) return text;
  const bool fromFile = where.line > 0;
  const fs::path base = fromFile ? fs::path(where.file).parent_path() : fs::path();
  const fs::path absolute = fs::absolute(base / fs::path(text));
  std::error_code error;
  const fs::path resolved = fs::weakly_canonical(absolute, error);
  return (error ? absolute.lexically_normal() : resolved).string();
}

// the typed value of a text that passed checkValue
Value toValue(const KeyDecl& decl, const std::string& text, const SourceLocation& where) {
  switch (decl.type) {
    case ValueType::Int:
      return value_text::parseInt(text).value;
    case ValueType::Real:
      return value_text::parseReal(text).value();
    case ValueType::Bool:
      return value_text::parseBool(text).value();
    case ValueType::Path:
      return resolvePath(text, where);
    case ValueType::String:
    case ValueType::Choice:
      return text;
  }
  return text;
}

std::string unknownKeyMessage(const Schema& schema, const RawEntry& entry) {
  std::string message = entry.where.str() + ": unknown key " + quoteText(entry.key) + " ";
  const std::string suggestion = schema.closest(entry.key);
  if (!suggestion.empty()) return message + "(did you mean " + suggestion + "?)";
  return message + "(run swarmsim --query <plugin> or see --print-config for known keys)";
}

}  // namespace

std::string checkValue(const KeyDecl& decl, const std::string& text) {
  const std::string problem = checkTypeAndRange(decl, text);
  if (!problem.empty() || !decl.check) return problem;
  // the declaration's own check; a check that throws reports its message the same way
  std::string extra;
  try {
    extra = decl.check(text);
  } catch (const std::exception& error) {
    extra = error.what();
    if (extra.empty()) extra = "rejected";
  }
  return extra.empty() ? "" : "value " + quoteText(text) + " is not valid: " + escapeText(extra);
}

Config validate(const Schema& schema, const RawProperties& raw) {
  Config config;
  // ENTRY's declaration, its key known and its value good (NOTE follows the value's problem)
  const auto checkedDecl = [&](const RawEntry& entry, const char* note) -> const KeyDecl& {
    const KeyDecl* decl = schema.find(entry.key);
    if (!decl) throw ConfigError(unknownKeyMessage(schema, entry));
    const std::string problem = checkValue(*decl, entry.value);
    if (!problem.empty()) {
      throw ConfigError(entry.where.str() + ": key " + quoteText(entry.key) + ": " + problem + note);
    }
    return *decl;
  };
  // every entry must be a known key with a good value, and given once
  for (const RawEntry& entry : raw.entries) {
    const KeyDecl& decl = checkedDecl(entry, "");
    const auto earlier = config.items.find(entry.key);
    if (earlier != config.items.end()) {
      throw ConfigError(entry.where.str() + ": key " + quoteText(entry.key) +
                        " given twice (first at " +
                        earlier->second.where.str() + "); use --set to override");
    }
    config.items.emplace(
        entry.key, Config::Item{decl.type, toValue(decl, entry.value, entry.where), entry.where});
  }
  // a value a --set replaced must have been good too: a file is valid on its own
  for (const RawEntry& entry : raw.overridden)
    checkedDecl(entry, " (even where --set replaces it)");
  // keys not given take their default; a required key must have been given
  for (const KeyDecl& decl : schema.keys()) {
    if (config.items.count(decl.name) != 0) continue;
    if (!decl.defaultText) {
      const std::string file = raw.file.empty() ? std::string() : escapeText(raw.file) + ": ";
      throw ConfigError(file + "missing required key '" + decl.name + "' (" + decl.doc + ")");
    }
    const SourceLocation byDefault;
    config.items.emplace(
        decl.name, Config::Item{decl.type, toValue(decl, *decl.defaultText, byDefault), byDefault});
  }
  return config;
}

}  // namespace swarmsim
