// properties_fuzz_test.cpp — random and mutated properties files through the parser and the
// validator: every outcome is a configuration or a ConfigError of one printable line; never a
// crash, a hang, another exception or a second line.
//
// A fixed seed and 3000 cases by default (a few seconds); SWARMSIM_FUZZ_CASES=N runs N and
// SWARMSIM_FUZZ_SEED=S another sequence. Run under tools/test asan for ASan and UBSan.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "sim/core_keys.h"
#include "swarmsim/config.h"
#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

// the cases' files: in /dev/shm (memory) where there is one, as thousands of small files on a
// busy disk take ten times as long; else in the temporary folder
class CaseDir {
 public:
  CaseDir() {
    std::error_code ec;
    const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm")
                                                          : fs::temp_directory_path();
    path_ = base / ("swarmsim_fuzz_" + std::to_string(::getpid()));
    fs::remove_all(path_, ec);
    fs::create_directories(path_);
  }
  ~CaseDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  CaseDir(const CaseDir&) = delete;
  CaseDir& operator=(const CaseDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

uint64_t fromEnvironment(const char* name, uint64_t fallback) {
  const char* text = std::getenv(name);
  return text && *text ? std::strtoull(text, nullptr, 10) : fallback;
}

// the starting points of mutation: the repository's own experiments and the scenarios' tiny
// one (core keys only, so that some mutants validate), each also copied into DIR by name so
// that their imports resolve
std::vector<std::string> corpusFiles(const fs::path& dir) {
  std::vector<fs::path> files = {SWARMSIM_SOURCE_DIR "/tests/scenarios/common/tiny.properties"};
  for (const auto& entry : fs::recursive_directory_iterator(SWARMSIM_SOURCE_DIR "/config")) {
    if (entry.path().extension() == ".properties") files.push_back(entry.path());
  }
  std::vector<std::string> texts;
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    texts.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    std::ofstream(dir / file.filename(), std::ios::binary) << texts.back();
  }
  return texts;
}

class Fuzzer {
 public:
  Fuzzer(uint64_t seed, const Schema& schema, const fs::path& dir)
      : rng_(Rng::stream(seed, StreamKind::Engine)), schema_(schema), dir_(dir) {}

  size_t below(size_t n) { return n == 0 ? 0 : static_cast<size_t>(rng_.next() % n); }
  bool chance(double p) { return rng_.uniform() < p; }

  // a byte that breaks things: NUL, control, DEL, high bytes, syntax characters
  char nastyByte() {
    static const std::string kNasty("\0\n\r\t\x1b\x7f\x80\xff#=()\\ '\"", 16);
    if (chance(0.5)) return kNasty[below(kNasty.size())];
    return static_cast<char>(below(256));
  }

  std::string value() {
    static const std::vector<std::string> kValues = {
        "", "0", "-0", "1", "-1", "1e1", "1e308", "1e309", "-1e400", "1e-400", "2.5e0", "0x10",
        "nan", "inf", "-inf", "1.", ".5", ".5e1", "+3", "++3", "1e+", "true", "false", "yes",
        "99999999999999999999999", "-9223372036854775808", "9223372036854775808",
        "2.00000000000000001e1", "wander", "none", "../data/arena_small.png", "/dev/zero",
        "/", "8x45", "uniform", std::string(300, '9')};
    std::string text = kValues[below(kValues.size())];
    if (chance(0.2)) text.insert(below(text.size() + 1), 1, nastyByte());
    return text;
  }

  std::string keyName() {
    if (chance(0.8)) return schema_.keys()[below(schema_.keys().size())].name;
    std::string key = "g";
    const size_t length = chance(0.05) ? 300 + below(70000) : below(20);
    for (size_t i = 0; i < length; ++i) key += static_cast<char>('a' + below(26));
    if (chance(0.1)) key[below(key.size())] = nastyByte();
    return key;
  }

  // a file of known and unknown keys with edge-case values
  std::string generated() {
    std::string text;
    const size_t lines = below(40);
    for (size_t i = 0; i < lines; ++i) {
      if (chance(0.05)) text += "import(" + importTarget() + ")\n";
      text += keyName() + (chance(0.9) ? " = " : " ") + value() + (chance(0.1) ? "\r\n" : "\n");
    }
    return text;
  }

  // a corpus file with bytes inserted, deleted, flipped, or lines cloned
  std::string mutated(std::string text) {
    const size_t edits = 1 + below(8);
    for (size_t i = 0; i < edits; ++i) {
      const size_t at = below(text.size() + 1);
      switch (below(6)) {
        case 0:
          text.insert(at, 1, nastyByte());
          break;
        case 1:
          text.erase(at, below(40));
          break;
        case 2:
          if (!text.empty()) text[below(text.size())] ^= static_cast<char>(1 + below(255));
          break;
        case 3:
          text.insert(at, text.substr(below(text.size() + 1), below(200)));
          break;
        case 4:
          text.insert(at, "\nimport(" + importTarget() + ")\n");
          break;
        default:
          // a very long line, past the limit or just under it
          text.insert(at, "\ngLong = " + std::string(chance(0.5) ? 70000 : 60000, 'x') + "\n");
      }
    }
    return text;
  }

  // one known key of the tiny experiment given an edge-case value by --set-like editing
  std::string edited(const std::string& text) {
    const std::string key = schema_.keys()[below(schema_.keys().size())].name;
    return text + (text.find(key + " =") == std::string::npos ? key + " = " + value() + "\n" : "");
  }

  // what an import points at: a chain (deep, or a cycle), a device, a folder, nothing
  std::string importTarget() {
    switch (below(6)) {
      case 0:
        return "/dev/zero";
      case 1:
        return ".";
      case 2:
        return "missing.properties";
      case 3:
        return "case.properties";  // itself: a cycle
      default: {
        const size_t depth = 1 + below(chance(0.3) ? 90 : 5);
        for (size_t i = 0; i < depth; ++i) {
          const bool last = i + 1 == depth;
          write("chain" + std::to_string(i) + ".properties",
                last ? generated() : "import(chain" + std::to_string(i + 1) + ".properties)\n");
        }
        return "chain0.properties";
      }
    }
  }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary | std::ios::trunc) << text;
  }

  // one case: the message of its error, or "" when it validated
  std::string runCase(const std::vector<std::string>& corpus) {
    // generated, a mutated corpus file (the tiny one half the time), or one edit of the tiny one
    const std::string& base = corpus[chance(0.5) ? 0 : below(corpus.size())];
    const double kind = rng_.uniform();
    write("case.properties", kind < 0.4 ? generated() : kind < 0.9 ? mutated(base) : edited(base));
    std::vector<std::string> sets;
    if (chance(0.3)) sets.push_back(keyName() + "=" + value());
    try {
      RawProperties raw = parsePropertiesFile(dir_ / "case.properties");
      applyOverrides(raw, sets);
      validate(schema_, raw);
      return "";
    } catch (const ConfigError& error) {
      return error.what();
    }
  }

 private:
  Rng rng_;
  const Schema& schema_;
  fs::path dir_;
};

TEST(PropertiesFuzz, EveryOutcomeIsAConfigOrOnePrintableLine) {
  const uint64_t cases = fromEnvironment("SWARMSIM_FUZZ_CASES", 3000);
  const uint64_t seed = fromEnvironment("SWARMSIM_FUZZ_SEED", 21);
  Schema schema;
  schema.add(coreKeys());
  CaseDir dir;
  const std::vector<std::string> corpus = corpusFiles(dir.path());
  ASSERT_FALSE(corpus.empty());
  Fuzzer fuzzer(seed, schema, dir.path());
  size_t errors = 0;
  for (uint64_t i = 0; i < cases; ++i) {
    const auto start = std::chrono::steady_clock::now();
    std::string message;
    try {
      message = fuzzer.runCase(corpus);
    } catch (const std::exception& error) {
      FAIL() << "case " << i << ": not a ConfigError: " << error.what();
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // (generous: a case takes a millisecond or so, even under ASan)
    ASSERT_LT(seconds, 5.0) << "case " << i << " is slow";
    if (message.empty()) continue;
    ++errors;
    ASSERT_LT(message.size(), 4000u) << "case " << i << ": " << message.substr(0, 300);
    for (const char c : message) {
      ASSERT_TRUE(c >= 0x20 && c <= 0x7E)
          << "case " << i << ": byte " << int(static_cast<unsigned char>(c)) << " in " << message;
    }
  }
  // most cases are errors, some are not: both paths were taken
  EXPECT_GT(errors, cases / 2);
  EXPECT_LT(errors, cases);
}

}  // namespace
}  // namespace swarmsim
