// properties_parser_test.cpp — syntax, imports, duplicates and --set overrides.
#include "config_test_util.h"

namespace swarmsim {
namespace {

using testing_config::configErrorOf;
using testing_config::TempDir;

RawProperties parse(const std::string& text) {
  return parsePropertiesText(text, "t.properties", ".");
}

// a compact "key=value|key=value" view of the entries, in order
std::string entriesOf(const RawProperties& raw) {
  std::string out;
  for (const RawEntry& entry : raw.entries) {
    if (!out.empty()) out += "|";
    out += entry.key + "=" + entry.value;
  }
  return out;
}

TEST(SourceLocation, Str) {
  EXPECT_EQ((SourceLocation{"config/x.properties", 12}.str()), "config/x.properties:12");
  EXPECT_EQ((SourceLocation{"command line", 0}.str()), "command line");
  EXPECT_EQ(SourceLocation{}.str(), "default");
}

TEST(PropertiesSyntax, KeyValueLinesKeepOrderAndLines) {
  const RawProperties raw = parse("gA = 1\ngB=two words\n\ngC =3");
  EXPECT_EQ(entriesOf(raw), "gA=1|gB=two words|gC=3");
  EXPECT_EQ(raw.entries[2].where.str(), "t.properties:4");
  EXPECT_EQ(raw.file, "t.properties");
}

TEST(PropertiesSyntax, CommentsWholeLineAndTrailing) {
  const RawProperties raw =
      parse("# a comment\n  # indented comment\ngA = 1 # trailing\ngB = x#y\n");
  EXPECT_EQ(entriesOf(raw), "gA=1|gB=x");
}

TEST(PropertiesSyntax, WhitespaceTabsAndCrlf) {
  const RawProperties raw = parse("\t gA\t=\t 5 \t\r\n\r\n  gB = b\r\n");
  EXPECT_EQ(entriesOf(raw), "gA=5|gB=b");
  EXPECT_EQ(raw.entries[1].where.line, 3);
}

TEST(PropertiesSyntax, ByteOrderMarkIgnored) {
  EXPECT_EQ(entriesOf(parse("\xEF\xBB\xBFgA = 1\n")), "gA=1");
}

TEST(PropertiesSyntax, ValueMayHoldEqualsAndBeEmpty) {
  const RawProperties raw = parse("gA = x=y\ngB =\ngC = # nothing\n");
  EXPECT_EQ(entriesOf(raw), "gA=x=y|gB=|gC=");
}

TEST(PropertiesSyntax, KeyNamesWithDotsDigitsUnderscores) {
  EXPECT_EQ(entriesOf(parse("_a.b_2 = 1\nA9 = 2")), "_a.b_2=1|A9=2");
}

TEST(PropertiesSyntax, LineWithoutEqualsIsAnError) {
  const std::string message = configErrorOf([] { parse("gA = 1\n\ngarbage here\n"); });
  EXPECT_CONTAINS(message, "t.properties:3: syntax error");
  EXPECT_CONTAINS(message, "'garbage here'");
}

TEST(PropertiesSyntax, BadKeyNames) {
  EXPECT_CONTAINS(configErrorOf([] { parse("9lives = 1"); }),
                  "t.properties:1: '9lives' is not a valid key name");
  EXPECT_CONTAINS(configErrorOf([] { parse("two words = 1"); }), "'two words' is not a valid key");
  EXPECT_CONTAINS(configErrorOf([] { parse("a-b = 1"); }), "'a-b' is not a valid key");
  EXPECT_CONTAINS(configErrorOf([] { parse("\n = 1"); }), "t.properties:2: syntax error: no key");
}

TEST(PropertiesSyntax, BadImportSyntax) {
  EXPECT_CONTAINS(configErrorOf([] { parse("import(a.properties"); }),
                  "t.properties:1: syntax error: expected 'import(path)'");
  EXPECT_CONTAINS(configErrorOf([] { parse("import() # none"); }),
                  "t.properties:1: import() needs a file path");
  EXPECT_CONTAINS(configErrorOf([] { parse("import(a) extra"); }), "expected 'import(path)'");
}

TEST(PropertiesSyntax, KeyNamedImportIsAKey) {
  EXPECT_EQ(entriesOf(parse("import = 3\nimported = 4")), "import=3|imported=4");
}

TEST(PropertiesSyntax, DuplicateInOneFile) {
  const std::string message = configErrorOf([] { parse("gMaxIt = 1\n# c\ngMaxIt = 2\n"); });
  EXPECT_EQ(message,
            "t.properties:3: key 'gMaxIt' given twice (first at t.properties:1); use --set to "
            "override");
}

TEST(PropertiesFile, MissingTopLevelFile) {
  TempDir dir;
  const std::string message =
      configErrorOf([&] { parsePropertiesFile(dir.path() / "nope.properties"); });
  EXPECT_CONTAINS(message, "cannot open properties file '" + dir.name("nope.properties") + "'");
}

TEST(PropertiesFile, NestedImportsResolvedRelativeToTheImportingFile) {
  TempDir dir;
  // top.properties -> sub/mid.properties -> sub/deeper/leaf.properties and ../side.properties
  dir.write("top.properties", "gTop = 1\nimport(sub/mid.properties)\ngAfter = 4\n");
  dir.write("sub/mid.properties", "import( deeper/leaf.properties ) # nested\ngMid = 2\n");
  dir.write("sub/deeper/leaf.properties", "gLeaf = 3\nimport(../../side.properties)\n");
  dir.write("side.properties", "gSide = 5\n");
  const RawProperties raw = parsePropertiesFile(dir.path() / "top.properties");
  EXPECT_EQ(entriesOf(raw), "gTop=1|gLeaf=3|gSide=5|gMid=2|gAfter=4");
  EXPECT_EQ(raw.file, dir.name("top.properties"));
  EXPECT_EQ(raw.find("gLeaf")->where.str(), dir.name("sub/deeper/leaf.properties") + ":1");
  EXPECT_EQ(raw.find("gSide")->where.str(), dir.name("side.properties") + ":1");
  EXPECT_EQ(raw.find("gAfter")->where.str(), dir.name("top.properties") + ":3");
}

TEST(PropertiesFile, ImportFromTextUsesBaseDir) {
  TempDir dir;
  dir.write("base.properties", "gBase = 7\n");
  const RawProperties raw =
      parsePropertiesText("import(base.properties)\ngOwn = 1", "inline", dir.path());
  EXPECT_EQ(entriesOf(raw), "gBase=7|gOwn=1");
}

TEST(PropertiesFile, MissingImportNamesTheImportingLine) {
  TempDir dir;
  dir.write("a.properties", "gA = 1\n\nimport(missing.properties)\n");
  const std::string message =
      configErrorOf([&] { parsePropertiesFile(dir.path() / "a.properties"); });
  EXPECT_EQ(message, dir.name("a.properties") + ":3: cannot open imported file '" +
                         dir.name("missing.properties") +
                         "': no such file, expected a properties file");
}

TEST(PropertiesFile, ImportingAFolderIsAnError) {
  TempDir dir;
  dir.write("sub/x.properties", "");
  dir.write("a.properties", "import(sub)\n");
  EXPECT_CONTAINS(configErrorOf([&] { parsePropertiesFile(dir.path() / "a.properties"); }),
                  "a.properties:1: cannot open imported file");
}

TEST(PropertiesFile, ImportCycleListsTheChain) {
  TempDir dir;
  dir.write("a.properties", "gA = 1\nimport(b.properties)\n");
  dir.write("b.properties", "import(./a.properties)\n");
  const std::string message =
      configErrorOf([&] { parsePropertiesFile(dir.path() / "a.properties"); });
  const std::string a = dir.name("a.properties");
  const std::string b = dir.name("b.properties");
  EXPECT_EQ(message, b + ":1: import cycle: " + a + " -> " + b + " -> " + a);
}

TEST(PropertiesFile, SelfImportIsACycle) {
  TempDir dir;
  dir.write("a.properties", "import(a.properties)\n");
  EXPECT_CONTAINS(configErrorOf([&] { parsePropertiesFile(dir.path() / "a.properties"); }),
                  "import cycle: " + dir.name("a.properties") + " -> " + dir.name("a.properties"));
}

TEST(PropertiesFile, DuplicateAcrossImportNamesBothPlaces) {
  TempDir dir;
  dir.write("base.properties", "gOther = 0\n\ngMaxIt = 10\n");
  dir.write("x.properties", "import(base.properties)\ngMaxIt = 20\n");
  const std::string message =
      configErrorOf([&] { parsePropertiesFile(dir.path() / "x.properties"); });
  EXPECT_EQ(message, dir.name("x.properties") + ":2: key 'gMaxIt' given twice (first at " +
                         dir.name("base.properties") + ":3); use --set to override");
}

TEST(PropertiesFile, SameFileImportedTwiceIsNamedAsSuch) {
  TempDir dir;
  dir.write("common.properties", "gC = 1\n");
  dir.write("top.properties", "import(common.properties)\nimport(common.properties)\n");
  EXPECT_EQ(configErrorOf([&] { parsePropertiesFile(dir.path() / "top.properties"); }),
            dir.name("top.properties") + ":2: '" + dir.name("common.properties") +
                "' is imported a second time (first by " + dir.name("top.properties") +
                ":1); a file may be read once");
  // also through two files importing one base
  dir.write("a.properties", "import(common.properties)\n");
  dir.write("b.properties", "import(common.properties)\n");
  dir.write("both.properties", "import(a.properties)\nimport(b.properties)\n");
  EXPECT_CONTAINS(configErrorOf([&] { parsePropertiesFile(dir.path() / "both.properties"); }),
                  "' is imported a second time (first by " + dir.name("a.properties") + ":1)");
}

TEST(PropertiesFile, ListsEveryFileRead) {
  TempDir dir;
  dir.write("base.properties", "gA = 1\n");
  dir.write("top.properties", "import(base.properties)\ngB = 2\n");
  const RawProperties raw = parsePropertiesFile(dir.path() / "top.properties");
  ASSERT_EQ(raw.files.size(), 2u);
  EXPECT_EQ(raw.files[0], dir.name("top.properties"));
  EXPECT_EQ(raw.files[1], dir.name("base.properties"));
}

TEST(Overrides, ReplaceOrAdd) {
  RawProperties raw = parse("gA = 1\ngB = 2\n");
  applyOverrides(raw, {"gB=20", " gNew = hello world "});
  EXPECT_EQ(entriesOf(raw), "gA=1|gB=20|gNew=hello world");
  EXPECT_EQ(raw.find("gB")->where.str(), "command line");
  EXPECT_EQ(raw.find("gNew")->where.str(), "command line");
  EXPECT_EQ(raw.find("gA")->where.str(), "t.properties:1");
}

TEST(Overrides, LastOfTheSameKeyWins) {
  RawProperties raw = parse("gA = 1\n");
  applyOverrides(raw, {"gA=2", "gA=3", "gZ=a", "gZ=b"});
  EXPECT_EQ(entriesOf(raw), "gA=3|gZ=b");
}

TEST(Overrides, EmptyValueAndEqualsInValueAreKept) {
  RawProperties raw;
  applyOverrides(raw, {"gA=", "gB=x=y"});
  EXPECT_EQ(entriesOf(raw), "gA=|gB=x=y");
}

TEST(Overrides, MalformedTextThrows) {
  RawProperties raw;
  EXPECT_EQ(configErrorOf([&] { applyOverrides(raw, {"gMaxIt"}); }),
            "--set 'gMaxIt': KEY=VALUE expected");
  EXPECT_CONTAINS(configErrorOf([&] { applyOverrides(raw, {"=5"}); }), "KEY=VALUE expected");
  EXPECT_CONTAINS(configErrorOf([&] { applyOverrides(raw, {"bad key=5"}); }),
                  "'bad key' is not a valid key name");
  EXPECT_CONTAINS(configErrorOf([&] { applyOverrides(raw, {"gA=1 # two"}); }), "cannot hold '#'");
  EXPECT_TRUE(raw.entries.empty());
}

}  // namespace
}  // namespace swarmsim
