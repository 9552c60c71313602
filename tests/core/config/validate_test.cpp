// validate_test.cpp — unknown keys, bad values, missing keys, custom checks, path resolution.
#include <filesystem>

#include "config_test_util.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;
using testing_config::configErrorOf;
using testing_config::TempDir;

Schema testSchema() {
  Schema schema;
  schema.add({intKey("gMaxIt", 1000, 1, 1e12, "iterations to run"),
              realKey("gSensorRange", 64, 1, 1000, "ray length in px"),
              realKey("gRate", 0.5, 0, 1, "a probability"),
              boolKey("gDisplay", false, "show a window"),
              choiceKey("gLearningMode", "baseline", {"baseline", "il", "evo", "evo_il"},
                        "how robots learn"),
              stringKey("gName", "", "a free text"),
              pathKey("gArena", "data/arena.png", "the arena bitmap")});
  return schema;
}

RawProperties fromText(const std::string& text) {
  return parsePropertiesText(text, "config/x.properties", "config");
}

std::string validateError(const std::string& text) {
  return configErrorOf([&] { validate(testSchema(), fromText(text)); });
}

TEST(Validate, DefaultsFillEveryKey) {
  const Config config = validate(testSchema(), fromText(""));
  EXPECT_EQ(config.items.size(), 7u);
  EXPECT_EQ(config.getInt("gMaxIt"), 1000);
  EXPECT_EQ(config.getReal("gSensorRange"), 64.0);
  EXPECT_EQ(config.getBool("gDisplay"), false);
  EXPECT_EQ(config.getString("gLearningMode"), "baseline");
  EXPECT_EQ(config.getString("gName"), "");
  EXPECT_EQ(config.where("gMaxIt").str(), "default");
}

TEST(Validate, ValuesFromTheFile) {
  const Config config = validate(
      testSchema(), fromText("gMaxIt = 1e6\ngRate = 0.25\ngDisplay = 1\ngLearningMode = evo_il\n"
                             "gName = two words\n"));
  EXPECT_EQ(config.getInt("gMaxIt"), 1000000);
  EXPECT_EQ(config.getReal("gRate"), 0.25);
  EXPECT_TRUE(config.getBool("gDisplay"));
  EXPECT_EQ(config.getString("gLearningMode"), "evo_il");
  EXPECT_EQ(config.getString("gName"), "two words");
  EXPECT_EQ(config.where("gRate").str(), "config/x.properties:2");
}

TEST(Validate, UnknownKeyWithSuggestion) {
  EXPECT_EQ(validateError("gMaxIt = 5\ngSensorRang = 3\n"),
            "config/x.properties:2: unknown key 'gSensorRang' (did you mean gSensorRange?)");
  EXPECT_CONTAINS(validateError("gmaxit = 5"), "(did you mean gMaxIt?)");
}

TEST(Validate, UnknownKeyWithoutSuggestion) {
  const std::string message = validateError("gCompletelyDifferent = 1");
  EXPECT_CONTAINS(message, "config/x.properties:1: unknown key 'gCompletelyDifferent' (run");
  EXPECT_CONTAINS(message, "--print-config");
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(Validate, BadIntegers) {
  EXPECT_EQ(validateError("gMaxIt = abc"),
            "config/x.properties:1: key 'gMaxIt': value 'abc' is not an integer");
  EXPECT_CONTAINS(validateError("gMaxIt = 1.5"), "value '1.5' is not an integer");
  EXPECT_CONTAINS(validateError("gMaxIt = 10x"), "value '10x' is not an integer");
  EXPECT_EQ(validateError("gMaxIt = -5"),
            "config/x.properties:1: key 'gMaxIt': value '-5' is out of range [1, 1e12]");
  EXPECT_CONTAINS(validateError("gMaxIt = 2e12"), "value '2e12' is out of range [1, 1e12]");
  EXPECT_CONTAINS(validateError("gMaxIt = 99999999999999999999"), "is out of range [1, 1e12]");
  EXPECT_CONTAINS(validateError("gMaxIt = 0"), "value '0' is out of range");
}

TEST(Validate, RangeBoundsAreInclusive) {
  const Config config = validate(testSchema(), fromText("gMaxIt = 1e12\ngRate = 0\n"));
  EXPECT_EQ(config.getInt("gMaxIt"), 1000000000000);
  EXPECT_EQ(validate(testSchema(), fromText("gRate = 1")).getReal("gRate"), 1.0);
}

TEST(Validate, BadReals) {
  EXPECT_EQ(validateError("gRate = fast"),
            "config/x.properties:1: key 'gRate': value 'fast' is not a finite real number");
  EXPECT_CONTAINS(validateError("gRate = inf"), "value 'inf' is not a finite real number");
  EXPECT_CONTAINS(validateError("gRate = nan"), "value 'nan' is not a finite real number");
  EXPECT_CONTAINS(validateError("gRate = 1.5"), "value '1.5' is out of range [0, 1]");
  EXPECT_CONTAINS(validateError("gRate = -0.001"), "value '-0.001' is out of range [0, 1]");
}

TEST(Validate, BadBoolean) {
  EXPECT_EQ(validateError("gDisplay = yes2"),
            "config/x.properties:1: key 'gDisplay': value 'yes2' is not a boolean (true/false "
            "or 1/0)");
  EXPECT_CONTAINS(validateError("gDisplay = yes"), "is not a boolean (true/false");
  EXPECT_CONTAINS(validateError("gDisplay = True"), "is not a boolean (true/false");
}

TEST(Validate, BadChoice) {
  EXPECT_EQ(validateError("gLearningMode = foo"),
            "config/x.properties:1: key 'gLearningMode': value 'foo' is not one of: baseline, il, "
            "evo, evo_il");
  EXPECT_CONTAINS(validateError("gLearningMode = IL"), "value 'IL' is not one of:");
}

TEST(Validate, EmptyValueOnlyForStrings) {
  EXPECT_EQ(validateError("gMaxIt ="),
            "config/x.properties:1: key 'gMaxIt': value is empty; expected an integer");
  EXPECT_CONTAINS(validateError("gLearningMode ="), "value is empty; expected one of: baseline");
  EXPECT_EQ(validate(testSchema(), fromText("gName =")).getString("gName"), "");
}

TEST(Validate, AFileValueIsCheckedEvenWhereSetReplacesIt) {
  RawProperties raw = fromText("gMaxIt = 1.5\n");
  applyOverrides(raw, {"gMaxIt=7"});
  EXPECT_EQ(configErrorOf([&] { validate(testSchema(), raw); }),
            "config/x.properties:1: key 'gMaxIt': value '1.5' is not an integer (even where --set "
            "replaces it)");
  RawProperties good = fromText("gMaxIt = 5\n");
  applyOverrides(good, {"gMaxIt=7"});
  EXPECT_EQ(validate(testSchema(), good).getInt("gMaxIt"), 7);
}

TEST(Validate, OverridesReportTheCommandLine) {
  RawProperties raw = fromText("gMaxIt = 5\n");
  applyOverrides(raw, {"gMaxIt=abc"});
  EXPECT_EQ(configErrorOf([&] { validate(testSchema(), raw); }),
            "command line: key 'gMaxIt': value 'abc' is not an integer");
  applyOverrides(raw, {"gMaxIt=7"});
  const Config config = validate(testSchema(), raw);
  EXPECT_EQ(config.getInt("gMaxIt"), 7);
  EXPECT_EQ(config.where("gMaxIt").str(), "command line");
  RawProperties unknown;
  applyOverrides(unknown, {"gMaxItt=7"});
  EXPECT_EQ(configErrorOf([&] { validate(testSchema(), unknown); }),
            "command line: unknown key 'gMaxItt' (did you mean gMaxIt?)");
}

TEST(Validate, MissingRequiredKeyNamesTheTopLevelFile) {
  Schema schema = testSchema();
  schema.add(intKey("gSeed", std::nullopt, 0, 1e9, "random seed"));
  EXPECT_EQ(configErrorOf([&] { validate(schema, fromText("gMaxIt = 3")); }),
            "config/x.properties: missing required key 'gSeed' (random seed)");
  EXPECT_EQ(configErrorOf([&] { validate(schema, RawProperties{}); }),
            "missing required key 'gSeed' (random seed)");
  RawProperties raw = fromText("");
  applyOverrides(raw, {"gSeed=4"});
  EXPECT_EQ(validate(schema, raw).getInt("gSeed"), 4);
}

TEST(Validate, DuplicateInHandMadeRawIsAnError) {
  RawProperties raw;
  raw.entries.push_back(RawEntry{"gMaxIt", "1", SourceLocation{"a", 1}});
  raw.entries.push_back(RawEntry{"gMaxIt", "2", SourceLocation{"b", 2}});
  EXPECT_EQ(configErrorOf([&] { validate(testSchema(), raw); }),
            "b:2: key 'gMaxIt' given twice (first at a:1); use --set to override");
}

TEST(CheckValue, CustomCheckMessageIsAppended) {
  Schema schema;
  const ValueCheck evenLength = [](const std::string& text) {
    return text.size() % 2 == 0 ? std::string() : std::string("an even number of letters");
  };
  schema.add(stringKey("gWord", "ab", "a word", evenLength));
  EXPECT_EQ(configErrorOf([&] { validate(schema, fromText("gWord = abc")); }),
            "config/x.properties:1: key 'gWord': value 'abc' is not valid: an even number of "
            "letters");
  EXPECT_EQ(validate(schema, fromText("gWord = abcd")).getString("gWord"), "abcd");
}

TEST(CheckValue, ThrowingCheckReportsItsMessage) {
  KeyDecl decl = stringKey("gLayout", std::nullopt, "rays", [](const std::string& text) {
    if (text != "ok") throw std::invalid_argument("three numbers expected");
    return std::string();
  });
  EXPECT_EQ(checkValue(decl, "bad"), "value 'bad' is not valid: three numbers expected");
  EXPECT_EQ(checkValue(decl, "ok"), "");
}

TEST(CheckValue, TypeIsCheckedBeforeTheCustomCheck) {
  KeyDecl decl = intKey("gN", 2, 0, 10, "");
  decl.check = [](const std::string&) { return std::string("odd"); };
  EXPECT_EQ(checkValue(decl, "x"), "value 'x' is not an integer");
  EXPECT_EQ(checkValue(decl, "3"), "value '3' is not valid: odd");
}

TEST(PathValues, RelativeToTheFileThatSetsThem) {
  TempDir dir;
  dir.write("top.properties", "import(sub/inner.properties)\n");
  dir.write("sub/inner.properties", "gArena = ../data/arena.png\n");
  const Config config = validate(testSchema(), parsePropertiesFile(dir.path() / "top.properties"));
  const fs::path expected = fs::weakly_canonical(dir.path()) / "data" / "arena.png";
  EXPECT_EQ(config.getPath("gArena"), expected);
  EXPECT_EQ(config.getString("gArena"), expected.string());
}

TEST(PathValues, AbsolutePathsStay) {
  TempDir dir;
  const fs::path absolute = fs::weakly_canonical(dir.path()) / "x.png";
  const Config config = validate(testSchema(), fromText("gArena = " + absolute.string()));
  EXPECT_EQ(config.getPath("gArena"), absolute);
}

TEST(PathValues, DefaultsAndOverridesRelativeToTheCurrentDirectory) {
  const fs::path cwd = fs::weakly_canonical(fs::current_path());
  EXPECT_EQ(validate(testSchema(), fromText("")).getPath("gArena"), cwd / "data" / "arena.png");
  RawProperties raw = fromText("gArena = a.png");
  applyOverrides(raw, {"gArena=maps/b.png"});
  EXPECT_EQ(validate(testSchema(), raw).getPath("gArena"), cwd / "maps" / "b.png");
}

TEST(PathValues, EmptyMeansNoFile) {
  EXPECT_EQ(validate(testSchema(), fromText("gArena = # none")).getString("gArena"), "");
  RawProperties raw;
  applyOverrides(raw, {"gArena="});
  EXPECT_EQ(validate(testSchema(), raw).getPath("gArena"), std::filesystem::path());
  Schema optional;
  optional.add(pathKey("gImage", "", "an optional image"));
  EXPECT_EQ(validate(optional, RawProperties{}).getString("gImage"), "");
}

TEST(PathValues, ExistenceIsNotChecked) {
  const Config config = validate(testSchema(), fromText("gArena = no/such/file.png"));
  EXPECT_EQ(config.getPath("gArena").filename(), "file.png");
}

}  // namespace
}  // namespace swarmsim
