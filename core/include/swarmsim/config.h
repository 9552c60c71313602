// swarmsim/config.h — typed, validated configuration from Roborobo-style .properties files.
//
// Every key is declared exactly once, by the module that reads it, as a KeyDecl (type, default,
// allowed range or choices, one-line doc). A properties file is parsed into RawProperties
// (syntax, imports, duplicates), then validated against a Schema into an immutable Config.
// Nothing reads raw strings after validation.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace swarmsim {

// bad input: the message is one complete line ("file:line: key 'gX': ... expected ...").
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// user text made safe for a one-line message: printable ASCII as it is, a line break as \n,
// a carriage return as \r, a tab as \t and every other byte (NUL, escapes, non-ASCII) as \xNN.
// Every message that quotes a value, a key, a file name or an argument passes it through this.
std::string escapeText(std::string_view text);
// the same, in single quotes: 'text'; past 200 bytes cut, with the length: 'tex'... (5000 bytes)
std::string quoteText(std::string_view text);

enum class ValueType { Int, Real, Bool, String, Choice, Path };
const char* valueTypeName(ValueType t);

// a check beyond type and range: returns "" when the text is fine, else what was expected.
using ValueCheck = std::function<std::string(const std::string& text)>;

struct KeyDecl {
  std::string name;
  ValueType type = ValueType::String;
  std::optional<std::string> defaultText;  // nullopt: the key is required
  double min = -std::numeric_limits<double>::infinity();  // Int and Real only (inclusive)
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // Choice only
  std::string doc;
  ValueCheck check;  // optional extra validation (e.g. a sensor layout)
};

// declaration helpers: intKey("gMaxIt", 1000, 1, 1e12, "iterations to run")
KeyDecl intKey(std::string name, std::optional<int64_t> def, double min, double max,
               std::string doc);
KeyDecl realKey(std::string name, std::optional<double> def, double min, double max,
                std::string doc);
KeyDecl boolKey(std::string name, std::optional<bool> def, std::string doc);
KeyDecl stringKey(std::string name, std::optional<std::string> def, std::string doc,
                  ValueCheck check = {});
KeyDecl choiceKey(std::string name, std::optional<std::string> def,
                  std::vector<std::string> choices, std::string doc);
// a file path; relative paths are resolved against the directory of the file that sets it
// (the current directory for --set and defaults). Existence is checked by the reader.
KeyDecl pathKey(std::string name, std::optional<std::string> def, std::string doc);

// the set of known keys (core + the selected plugin).
class Schema {
 public:
  void add(KeyDecl decl);  // throws std::logic_error on a second declaration of a name
  void add(const std::vector<KeyDecl>& decls);
  const KeyDecl* find(std::string_view name) const;
  const std::vector<KeyDecl>& keys() const { return keys_; }
  // the known key closest to a misspelled one (edit distance), or "" when none is close or
  // the name is longer than kMaxSuggestedLength (the work grows with its length)
  std::string closest(std::string_view name) const;
  static constexpr size_t kMaxSuggestedLength = 200;

 private:
  std::vector<KeyDecl> keys_;
  std::map<std::string, size_t, std::less<>> index_;
};

struct SourceLocation {
  std::string file;  // "" for defaults, "command line" for --set
  int line = 0;
  std::string str() const;  // "file:line", "command line" or "default"
};

// a key = value line as written, before validation
struct RawEntry {
  std::string key;
  std::string value;
  SourceLocation where;
};

// the result of reading a file and its imports: every entry, with where it came from.
struct RawProperties {
  std::vector<RawEntry> entries;
  std::vector<RawEntry> overridden;  // file entries a --set replaced: still checked
  std::vector<std::string> files;    // every file read, the top-level one first
  std::string file;  // the top-level file name, for messages about keys it lacks ("" if none)
  const RawEntry* find(std::string_view key) const;
};

// reads FILE and its import(...)s. Syntax errors, import cycles, a file imported twice,
// missing files and keys given twice (in one file or across imports) throw ConfigError.
RawProperties parsePropertiesFile(const std::filesystem::path& file);
RawProperties parsePropertiesText(std::string_view text, const std::string& fileName,
                                  const std::filesystem::path& baseDir);

// applies --set KEY=VALUE overrides (the only way to override a value); throws on bad syntax.
void applyOverrides(RawProperties& raw, const std::vector<std::string>& overrides);

using Value = std::variant<int64_t, double, bool, std::string>;

// an immutable, validated configuration: every key of the schema has a typed value.
class Config {
 public:
  int64_t getInt(std::string_view key) const;
  double getReal(std::string_view key) const;  // an Int key may be read as Real
  bool getBool(std::string_view key) const;
  const std::string& getString(std::string_view key) const;  // String, Choice and Path keys
  std::filesystem::path getPath(std::string_view key) const;
  bool has(std::string_view key) const;
  const SourceLocation& where(std::string_view key) const;
  // the fully resolved configuration, defaults included, in properties syntax with docs
  std::string toProperties(const Schema& schema) const;
  // one entry's text as it would be written back
  std::string text(std::string_view key) const;

  struct Item {
    ValueType type;
    Value value;
    SourceLocation where;
  };
  std::map<std::string, Item, std::less<>> items;

 private:
  const Item& item(std::string_view key, const char* wanted) const;
};

// validates RAW against SCHEMA: unknown keys ("did you mean"), bad values and missing required
// keys throw ConfigError naming file, line, key, value and what is allowed.
Config validate(const Schema& schema, const RawProperties& raw);

// checks one value text against a declaration; returns "" if fine, else what was expected.
std::string checkValue(const KeyDecl& decl, const std::string& text);

}  // namespace swarmsim
