// hostile_input_test.cpp — the parser and validator against input meant to break them: control
// bytes, devices, FIFOs, deep imports, long lines and keys, inexact integers.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "config_test_util.h"
#include "config/value_text.h"
#include "swarmsim/config.h"

namespace swarmsim {
namespace {

using testing_config::configErrorOf;
using testing_config::TempDir;

// a message fit for a terminal: one line of printable ASCII
bool isOneCleanLine(const std::string& text) {
  if (text.empty()) return false;
  for (const char c : text) {
    if (c < 0x20 || c > 0x7E) return false;
  }
  return true;
}

TEST(EscapeText, KeepsPrintableAsciiAndEscapesTheRest) {
  EXPECT_EQ(escapeText("gMaxIt = 10 #'\\"), "gMaxIt = 10 #'\\");
  EXPECT_EQ(escapeText(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(escapeText("a\nb\rc\td"), "a\\nb\\rc\\td");
  EXPECT_EQ(escapeText("\x1b[31m\x7f"), "\\x1b[31m\\x7f");
  EXPECT_EQ(escapeText("caf\xc3\xa9"), "caf\\xc3\\xa9");
}

TEST(EscapeText, QuoteCutsLongTextAndSaysItsLength) {
  EXPECT_EQ(quoteText("x\n"), "'x\\n'");
  const std::string quoted = quoteText(std::string(5000, 'k'));
  EXPECT_EQ(quoted, "'" + std::string(200, 'k') + "'... (5000 bytes)");
}

TEST(HostileProperties, ControlBytesAreNamedEscapedOnOneLine) {
  // NUL, ESC, a lone CR and DEL, each starting a value: the line names the byte and its column
  for (const std::string& bad : {std::string("\0" "0.5", 4), std::string("\x1b[2J"),
                                 std::string("\r2"), std::string("\x7f" "7")}) {
    const std::string message =
        configErrorOf([&] { parsePropertiesText("gTokenRadius = " + bad + "\n", "t", "."); });
    EXPECT_TRUE(isOneCleanLine(message)) << message;
    EXPECT_EQ(message.rfind("t:1: control byte \\", 0), 0u) << message;
    EXPECT_NE(message.find("at column 16"), std::string::npos) << message;
    EXPECT_NE(message.find("expected printable text"), std::string::npos) << message;
  }
  // (CRLF line ends and tabs are text)
  EXPECT_NO_THROW(parsePropertiesText("gA = 1\r\n\tgB\t= 2\r\n", "t", "."));
}

TEST(HostileProperties, DevicesAndFifosAreRefusedBeforeReading) {
  TempDir dir;
  const std::string fifo = dir.name("pipe.properties");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(configErrorOf([&] { parsePropertiesFile(fifo); }),
            "cannot open properties file '" + fifo +
                "': it is a FIFO (named pipe), expected a properties file");
  EXPECT_EQ(configErrorOf([] { parsePropertiesFile("/dev/zero"); }),
            "cannot open properties file '/dev/zero': it is a character device, expected a "
            "properties file");
  EXPECT_NE(configErrorOf([&] { parsePropertiesFile(dir.path()); }).find("it is a directory"),
            std::string::npos);
  // an import of a device names the importing line
  dir.write("a.properties", "gA = 1\nimport(/dev/full)\n");
  EXPECT_EQ(configErrorOf([&] { parsePropertiesFile(dir.path() / "a.properties"); }),
            dir.name("a.properties") +
                ":2: cannot open imported file '/dev/full': it is a character device, expected a "
                "properties file");
}

TEST(HostileProperties, ImportsNestAtMost64Deep) {
  TempDir dir;
  // (built by append: gcc 12 warns falsely on "c" + std::to_string(i))
  const auto named = [](int i) {
    std::string name(1, 'c');
    name.append(std::to_string(i));
    return name;
  };
  const auto chain = [&](int depth) {
    for (int i = 0; i < depth; ++i) {
      std::string line("import(");
      line.append(named(i + 1)).append(")\n");
      dir.write(named(i), line);
    }
    dir.write(named(depth), "gA = 1\n");
  };
  // 64 files deep is read; 65 is refused at the 64th, whose line is named
  chain(63);
  EXPECT_NO_THROW(parsePropertiesFile(dir.path() / "c0"));
  chain(64);
  const std::string message = configErrorOf([&] { parsePropertiesFile(dir.path() / "c0"); });
  EXPECT_EQ(message.rfind(dir.name("c63") + ":1: imports nest more than 64 files deep", 0), 0u)
      << message;
  // a chain thousands deep (a stack overflow before) ends the same way
  chain(3000);
  EXPECT_TRUE(isOneCleanLine(configErrorOf([&] { parsePropertiesFile(dir.path() / "c0"); })));
}

TEST(HostileProperties, LinesAreAtMost64KiB) {
  const std::string fits(65536 - 5, 'a');
  EXPECT_NO_THROW(parsePropertiesText("gA = " + fits + "\n", "t", "."));
  EXPECT_EQ(configErrorOf([&] { parsePropertiesText("gA = " + fits + "b\n", "t", "."); }),
            "t:1: line is longer than 64 KiB; expected 'key = value'");
}

TEST(HostileProperties, NoSuggestionIsLookedForPastTwoHundredCharacters) {
  Schema schema;
  schema.add(intKey("gMaxIt", 10, 1, 1e9, "iterations"));
  EXPECT_EQ(schema.closest("gMaxItt"), "gMaxIt");
  EXPECT_EQ(schema.closest("gMaxIt" + std::string(300, 't')), "");
  // the validator's message for a megabyte key is one short line
  RawProperties raw;
  raw.entries.push_back(RawEntry{std::string(1 << 20, 'g'), "1", SourceLocation{"f", 2}});
  const std::string message = configErrorOf([&] { validate(schema, raw); });
  EXPECT_LT(message.size(), 400u) << message.substr(0, 400);
  EXPECT_NE(message.find("(1048576 bytes)"), std::string::npos);
}

TEST(HostileProperties, ManySetOverridesStayLinear) {
  RawProperties raw;
  std::vector<std::string> sets;
  for (int i = 0; i < 100000; ++i) sets.push_back("gK" + std::to_string(i) + "=1");
  applyOverrides(raw, sets);
  EXPECT_EQ(raw.entries.size(), 100000u);
  applyOverrides(raw, {"gK7=2"});
  EXPECT_EQ(raw.find("gK7")->value, "2");
  EXPECT_EQ(raw.entries.size(), 100000u);
}

TEST(ExactIntegers, ScientificNotationMustBeExactlyWhole) {
  using value_text::IntStatus;
  using value_text::parseInt;
  EXPECT_EQ(parseInt("1e1").value, 10);
  EXPECT_EQ(parseInt("2.5e3").value, 2500);
  EXPECT_EQ(parseInt("-1.5E+2").value, -150);
  EXPECT_EQ(parseInt("0.000000000000000000000001e24").value, 1);
  EXPECT_EQ(parseInt("-9.223372036854775808e18").value, INT64_MIN);
  EXPECT_EQ(parseInt("0e99999999999999999999999").value, 0);
  // a double would round these to whole numbers; they are not
  EXPECT_EQ(parseInt("2.00000000000000001e1").status, IntStatus::NotAnInteger);
  EXPECT_EQ(parseInt("9.0071992547409931e15").status, IntStatus::NotAnInteger);
  EXPECT_EQ(parseInt("25e-1").status, IntStatus::NotAnInteger);
  EXPECT_EQ(parseInt("1e-99999999999999999999").status, IntStatus::NotAnInteger);
  EXPECT_EQ(parseInt("e5").status, IntStatus::NotAnInteger);
  EXPECT_EQ(parseInt("1e").status, IntStatus::NotAnInteger);
  EXPECT_EQ(parseInt("1e+-2").status, IntStatus::NotAnInteger);
  EXPECT_EQ(parseInt("9.223372036854775808e18").status, IntStatus::OutOfRange);
  EXPECT_EQ(parseInt("1e19").status, IntStatus::OutOfRange);
  EXPECT_EQ(parseInt("1e99999999999999999999").status, IntStatus::OutOfRange);
}

}  // namespace
}  // namespace swarmsim
