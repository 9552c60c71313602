// properties_parser.cpp — Roborobo-style .properties files: syntax, imports, duplicates, --set.
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <utility>

#include "config/text.h"
#include "swarmsim/config.h"

namespace swarmsim {

namespace fs = std::filesystem;
using config_text::isKeyName;
using config_text::trim;

std::string SourceLocation::str() const {
  if (file.empty()) return "default";
  if (line <= 0) return file;
  return file + ":" + std::to_string(line);
}

const RawEntry* RawProperties::find(std::string_view key) const {
  for (const RawEntry& entry : entries) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

namespace {

// a file's identity for cycle detection: the same file reached by two spellings is one file
fs::path identity(const fs::path& file) {
  std::error_code error;
  fs::path canonical = fs::weakly_canonical(file, error);
  return error ? fs::absolute(file).lexically_normal() : canonical;
}

// reads a file and its imports into one list of entries, refusing a key given twice
class PropertiesReader {
 public:
  RawProperties result;

  // reads FILE (its name as shown in messages); FROM is the import line, if any
  void readFile(const fs::path& file, const SourceLocation* from) {
    const std::string name = file.string();
    checkNoCycle(file, name, from);
    // (a file reached twice without a cycle, say two files importing one base: its keys would
    // be given twice, each "first" at itself; said here as what it is)
    const auto [first, isNew] =
        readAt_.emplace(identity(file), from ? from->str() : std::string("the command line"));
    if (!isNew) {
      throw ConfigError((from ? from->str() + ": " : std::string()) + "'" + name +
                        "' is imported a second time (first by " + first->second +
                        "); a file may be read once");
    }
    result.files.push_back(name);
    std::ifstream in(file, std::ios::binary);
    if (!in || fs::is_directory(file)) {
      if (from) {
        throw ConfigError(from->str() + ": cannot open imported file '" + name + "'");
      }
      throw ConfigError("cannot open properties file '" + name + "'");
    }
    std::ostringstream text;
    text << in.rdbuf();
    readText(text.str(), name, file.parent_path(), identity(file));
  }

  // reads TEXT, the content of the file NAME; imports are resolved against BASE_DIR
  void readText(std::string_view text, const std::string& name, const fs::path& baseDir,
                const fs::path& id) {
    chainNames_.push_back(name);
    chainIds_.push_back(id);
    // a UTF-8 byte order mark is not part of the first line
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    int lineNumber = 0;
    size_t start = 0;
    while (start <= text.size()) {
      size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      readLine(text.substr(start, end - start), SourceLocation{name, ++lineNumber}, baseDir);
      start = end + 1;
    }
    chainNames_.pop_back();
    chainIds_.pop_back();
  }

 private:
  void checkNoCycle(const fs::path& file, const std::string& name, const SourceLocation* from) {
    const fs::path id = identity(file);
    for (size_t i = 0; i < chainIds_.size(); ++i) {
      if (chainIds_[i] != id) continue;
      // the chain from the file that is imported again, back to itself
      std::string chain;
      for (size_t j = i; j < chainNames_.size(); ++j) chain += chainNames_[j] + " -> ";
      chain += name;
      throw ConfigError((from ? from->str() + ": " : std::string()) + "import cycle: " + chain);
    }
  }

  void readLine(std::string_view line, const SourceLocation& where, const fs::path& baseDir) {
    // a '#' anywhere starts a comment; CR (from CRLF files) and surrounding spaces are dropped
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) return;
    if (isImport(line)) {
      readImport(line, where, baseDir);
      return;
    }
    const size_t equals = line.find('=');
    if (equals == std::string_view::npos) {
      throw ConfigError(where.str() + ": syntax error: expected 'key = value' or 'import(path)'," +
                        " got '" + std::string(line) + "'");
    }
    const std::string key(trim(line.substr(0, equals)));
    if (key.empty()) throw ConfigError(where.str() + ": syntax error: no key before '='");
    if (!isKeyName(key)) {
      throw ConfigError(where.str() + ": '" + key +
                        "' is not a valid key name (letters, digits, '_' and '.', not starting " +
                        "with a digit)");
    }
    add(RawEntry{key, std::string(trim(line.substr(equals + 1))), where});
  }

  // "import" then optional spaces then '('
  static bool isImport(std::string_view line) {
    if (line.substr(0, 6) != "import") return false;
    const std::string_view rest = trim(line.substr(6));
    return !rest.empty() && rest[0] == '(';
  }

  void readImport(std::string_view line, const SourceLocation& where, const fs::path& baseDir) {
    const std::string_view rest = trim(line.substr(6));
    if (rest.back() != ')') {
      throw ConfigError(where.str() + ": syntax error: expected 'import(path)', got '" +
                        std::string(line) + "'");
    }
    const std::string_view relative = trim(rest.substr(1, rest.size() - 2));
    if (relative.empty()) throw ConfigError(where.str() + ": import() needs a file path");
    // relative to the importing file's directory (an absolute path stays as it is)
    const fs::path file = (baseDir / fs::path(relative)).lexically_normal();
    readFile(file, &where);
  }

  void add(RawEntry entry) {
    const auto [first, isNew] = firstIndex_.emplace(entry.key, result.entries.size());
    if (!isNew) {
      const RawEntry& earlier = result.entries[first->second];
      throw ConfigError(entry.where.str() + ": key '" + entry.key + "' given twice (first at " +
                        earlier.where.str() + "); use --set to override");
    }
    result.entries.push_back(std::move(entry));
  }

  std::map<std::string, size_t> firstIndex_;  // key -> its entry
  std::map<fs::path, std::string> readAt_;    // file read -> where it was imported
  std::vector<std::string> chainNames_;       // the files being read, outermost first
  std::vector<fs::path> chainIds_;            // the same, as canonical paths
};

}  // namespace

RawProperties parsePropertiesFile(const fs::path& file) {
  PropertiesReader reader;
  reader.result.file = file.string();
  reader.readFile(file, nullptr);
  return std::move(reader.result);
}

RawProperties parsePropertiesText(std::string_view text, const std::string& fileName,
                                  const fs::path& baseDir) {
  PropertiesReader reader;
  reader.result.file = fileName;
  reader.readText(text, fileName, baseDir, identity(fileName));
  return std::move(reader.result);
}

void applyOverrides(RawProperties& raw, const std::vector<std::string>& overrides) {
  for (const std::string& text : overrides) {
    const std::string what = "--set '" + text + "': ";
    const size_t equals = text.find('=');
    if (equals == std::string::npos) throw ConfigError(what + "KEY=VALUE expected");
    const std::string key(trim(std::string_view(text).substr(0, equals)));
    if (!isKeyName(key)) {
      throw ConfigError(what + "'" + key + "' is not a valid key name; KEY=VALUE expected");
    }
    const std::string value(trim(std::string_view(text).substr(equals + 1)));
    if (!config_text::isWritableValue(value)) {
      throw ConfigError(what + "a value cannot hold '#' or a line break; KEY=VALUE expected");
    }
    // replaces the entry from the files, or adds one; a later --set of the same key wins
    const SourceLocation commandLine{"command line", 0};
    bool replaced = false;
    for (RawEntry& entry : raw.entries) {
      if (entry.key != key) continue;
      if (entry.where.line > 0) raw.overridden.push_back(entry);  // (a file's, not a --set's)
      entry.value = value;
      entry.where = commandLine;
      replaced = true;
    }
    if (!replaced) raw.entries.push_back(RawEntry{key, value, commandLine});
  }
}

}  // namespace swarmsim
