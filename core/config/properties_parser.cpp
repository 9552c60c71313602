// properties_parser.cpp — Roborobo-style .properties files: syntax, imports, duplicates, --set.
#include <map>
#include <system_error>
#include <utility>

#include "config/input_file.h"
#include "config/text.h"
#include "swarmsim/config.h"

namespace swarmsim {

namespace fs = std::filesystem;
using config_text::isKeyName;
using config_text::trim;

namespace {
// the limits of what is read: a properties file is a few KiB, an import chain a few deep
constexpr size_t kMaxPropertiesBytes = size_t{16} << 20;
constexpr size_t kMaxLineBytes = size_t{64} << 10;
constexpr size_t kMaxImportDepth = 64;
}  // namespace

std::string SourceLocation::str() const {
  if (file.empty()) return "default";
  if (line <= 0) return escapeText(file);
  return escapeText(file) + ":" + std::to_string(line);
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
    const std::string at = from ? from->str() + ": " : std::string();
    checkNoCycle(file, name, from);
    // imports nest at most kMaxImportDepth deep (a chain that long is a generated mistake)
    if (chainNames_.size() >= kMaxImportDepth) {
      throw ConfigError(at + "imports nest more than " + std::to_string(kMaxImportDepth) +
                        " files deep (at " + quoteText(name) + ", from " +
                        quoteText(chainNames_.front()) + "); expected a shallower import chain");
    }
    // (a file reached twice without a cycle, say two files importing one base: its keys would
    // be given twice, each "first" at itself; said here as what it is)
    const auto [first, isNew] =
        readAt_.emplace(identity(file), from ? from->str() : std::string("the command line"));
    if (!isNew) {
      throw ConfigError(at + quoteText(name) + " is imported a second time (first by " +
                        first->second + "); a file may be read once");
    }
    result.files.push_back(name);
    // a regular file of at most kMaxPropertiesBytes (never a directory, FIFO or device)
    std::string reason;
    const std::optional<std::string> text = input_file::read(file, kMaxPropertiesBytes, reason);
    if (!text) {
      throw ConfigError(at + (from ? "cannot open imported file " : "cannot open properties file ") +
                        quoteText(name) + ": " + reason + ", expected a properties file");
    }
    readText(*text, name, file.parent_path(), identity(file));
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
      const SourceLocation where{name, ++lineNumber};
      if (end - start > kMaxLineBytes) {
        throw ConfigError(where.str() + ": line is longer than " +
                          input_file::sizeText(kMaxLineBytes) + "; expected 'key = value'");
      }
      readLine(text.substr(start, end - start), where, baseDir);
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
      // the chain from the file that is imported again, back to itself (a long one: its two
      // first and its last files)
      std::string chain;
      for (size_t j = i; j < chainNames_.size(); ++j) {
        if (j == i + 2 && chainNames_.size() - j > 1) {
          chain += "... (" + std::to_string(chainNames_.size() - j - 1) + " more) -> ";
          j = chainNames_.size() - 1;
        }
        chain += escapeText(chainNames_[j]) + " -> ";
      }
      chain += escapeText(name);
      throw ConfigError((from ? from->str() + ": " : std::string()) + "import cycle: " + chain);
    }
  }

  void readLine(std::string_view line, const SourceLocation& where, const fs::path& baseDir) {
    // a '#' anywhere starts a comment; CR (from CRLF files) and surrounding spaces are dropped
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) return;
    // no control bytes: a NUL, a lone CR (old Mac line ends) or an escape sequence is not text
    const size_t control = config_text::findControlByte(line);
    if (control != std::string_view::npos) {
      throw ConfigError(where.str() + ": control byte " +
                        escapeText(line.substr(control, 1)) + " at column " +
                        std::to_string(control + 1) + " in " + quoteText(line) +
                        "; expected printable text (lines end with LF or CRLF)");
    }
    if (isImport(line)) {
      readImport(line, where, baseDir);
      return;
    }
    const size_t equals = line.find('=');
    if (equals == std::string_view::npos) {
      throw ConfigError(where.str() + ": syntax error: expected 'key = value' or 'import(path)'," +
                        " got " + quoteText(line));
    }
    const std::string key(trim(line.substr(0, equals)));
    if (key.empty()) throw ConfigError(where.str() + ": syntax error: no key before '='");
    if (!isKeyName(key)) {
      throw ConfigError(where.str() + ": " + quoteText(key) +
                        " is not a valid key name (letters, digits, '_' and '.', not starting " +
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
      throw ConfigError(where.str() + ": syntax error: expected 'import(path)', got " +
                        quoteText(line));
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
      throw ConfigError(entry.where.str() + ": key " + quoteText(entry.key) +
                        " given twice (first at " +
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
  // each key's entries, so that many --set options stay linear
  std::map<std::string, std::vector<size_t>, std::less<>> entriesOf;
  for (size_t i = 0; i < raw.entries.size(); ++i) entriesOf[raw.entries[i].key].push_back(i);
  for (const std::string& text : overrides) {
    const std::string what = "--set " + quoteText(text) + ": ";
    const size_t equals = text.find('=');
    if (equals == std::string::npos) throw ConfigError(what + "KEY=VALUE expected");
    const std::string key(trim(std::string_view(text).substr(0, equals)));
    if (!isKeyName(key)) {
      throw ConfigError(what + quoteText(key) + " is not a valid key name; KEY=VALUE expected");
    }
    const std::string value(trim(std::string_view(text).substr(equals + 1)));
    if (!config_text::isWritableValue(value)) {
      throw ConfigError(what +
                        "a value cannot hold '#' or a control byte (a line break, NUL, an " +
                        "escape); KEY=VALUE expected");
    }
    // replaces the entry from the files, or adds one; a later --set of the same key wins
    const SourceLocation commandLine{"command line", 0};
    std::vector<size_t>& indices = entriesOf[key];
    for (const size_t i : indices) {
      RawEntry& entry = raw.entries[i];
      if (entry.where.line > 0) raw.overridden.push_back(entry);  // (a file's, not a --set's)
      entry.value = value;
      entry.where = commandLine;
    }
    if (indices.empty()) {
      indices.push_back(raw.entries.size());
      raw.entries.push_back(RawEntry{key, value, commandLine});
    }
  }
}

}  // namespace swarmsim
