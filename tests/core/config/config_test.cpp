// config_test.cpp — typed getters, text of values, and toProperties round trips.
#include <limits>
#include <stdexcept>

#include "config_test_util.h"

namespace swarmsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Schema roundTripSchema() {
  Schema schema;
  schema.add({intKey("gMaxIt", 1000, 1, 1e12, "iterations to run"),
              intKey("gOffset", -3, -kInf, kInf, "any integer"),
              realKey("gRate", 0.1, 0, 1, "a probability"),
              realKey("gScale", 1e-7, -kInf, kInf, "a tiny number"),
              boolKey("gDisplay", false, "show a window"),
              choiceKey("gLearningMode", "baseline", {"baseline", "il", "evo", "evo_il"},
                        "how robots learn"),
              stringKey("gName", "", "a free text"),
              stringKey("gLayout", "0,0,0; 0,0,90", "ray layout"),
              pathKey("gArena", "data/arena.png", "the arena bitmap"),
              intKey("gSeed", std::nullopt, 0, 1e9, "random seed")});
  return schema;
}

Config sampleConfig() {
  RawProperties raw = parsePropertiesText(
      "gMaxIt = 2.5e3\ngRate = 0.3\ngDisplay = 1\ngLearningMode = evo\ngName = hello world\n"
      "gSeed = 17\n",
      "cfg/x.properties", "cfg");
  applyOverrides(raw, {"gScale=-0.000123"});
  return validate(roundTripSchema(), raw);
}

TEST(ConfigGetters, TypedValues) {
  const Config config = sampleConfig();
  EXPECT_EQ(config.getInt("gMaxIt"), 2500);
  EXPECT_EQ(config.getReal("gMaxIt"), 2500.0);  // an Int key read as Real
  EXPECT_EQ(config.getReal("gRate"), 0.3);
  EXPECT_TRUE(config.getBool("gDisplay"));
  EXPECT_EQ(config.getString("gLearningMode"), "evo");
  EXPECT_EQ(config.getString("gArena"), config.getPath("gArena").string());
  EXPECT_TRUE(config.has("gSeed"));
  EXPECT_FALSE(config.has("gNope"));
}

TEST(ConfigGetters, ProgrammingErrorsAreLogicErrors) {
  const Config config = sampleConfig();
  EXPECT_THROW(config.getInt("gNope"), std::logic_error);
  EXPECT_THROW(config.where("gNope"), std::logic_error);
  EXPECT_THROW(config.text("gNope"), std::logic_error);
  EXPECT_THROW(config.getInt("gRate"), std::logic_error);
  EXPECT_THROW(config.getReal("gDisplay"), std::logic_error);
  EXPECT_THROW(config.getBool("gMaxIt"), std::logic_error);
  EXPECT_THROW(config.getString("gMaxIt"), std::logic_error);
  EXPECT_THROW(config.getPath("gName"), std::logic_error);
  try {
    config.getInt("gRate");
  } catch (const std::logic_error& error) {
    EXPECT_STREQ(error.what(), "config: key 'gRate' is a real key, read as int");
  }
}

TEST(ConfigText, ValuesAsTheyWouldBeWritten) {
  const Config config = sampleConfig();
  EXPECT_EQ(config.text("gMaxIt"), "2500");
  EXPECT_EQ(config.text("gOffset"), "-3");
  EXPECT_EQ(config.text("gRate"), "0.3");
  EXPECT_EQ(config.text("gScale"), "-0.000123");
  EXPECT_EQ(config.text("gDisplay"), "true");
  EXPECT_EQ(config.text("gLearningMode"), "evo");
  EXPECT_EQ(config.text("gName"), "hello world");
  EXPECT_EQ(config.text("gSeed"), "17");
}

TEST(ConfigToProperties, DocLineThenValueInSchemaOrder) {
  const Config config = sampleConfig();
  const std::string text = config.toProperties(roundTripSchema());
  EXPECT_CONTAINS(text,
                  "# iterations to run (int, default 1000, range [1, 1e12]) [set at "
                  "cfg/x.properties:1]\ngMaxIt = 2500\n");
  EXPECT_CONTAINS(text, "# any integer (int, default -3)\ngOffset = -3\n");
  EXPECT_CONTAINS(text, "# a probability (real, default 0.1, range [0, 1])");
  EXPECT_CONTAINS(text, "[set at command line]\ngScale = -0.000123\n");
  EXPECT_CONTAINS(text,
                  "# how robots learn (choice, default baseline, one of: baseline, il, evo, "
                  "evo_il) [set at cfg/x.properties:4]\ngLearningMode = evo\n");
  EXPECT_CONTAINS(text, "# a free text (string, default \"\") [set at");
  EXPECT_CONTAINS(text, "# random seed (int, required, range [0, 1e9])");
  EXPECT_LT(text.find("gMaxIt ="), text.find("gOffset ="));
  EXPECT_LT(text.find("gArena ="), text.find("gSeed ="));
}

TEST(ConfigToProperties, ParsesBackToTheSameConfig) {
  const Schema schema = roundTripSchema();
  const Config original = sampleConfig();
  const std::string text = original.toProperties(schema);
  const Config again = validate(schema, parsePropertiesText(text, "printed.properties", "."));
  ASSERT_EQ(again.items.size(), original.items.size());
  for (const auto& [key, item] : original.items) {
    EXPECT_EQ(again.items.at(key).type, item.type) << key;
    EXPECT_EQ(again.items.at(key).value, item.value) << key;
  }
  // and printing again gives the same values (only the "set at" notes differ)
  EXPECT_EQ(again.text("gArena"), original.text("gArena"));
}

TEST(ConfigToProperties, RealsRoundTripExactly) {
  Schema schema;
  schema.add(realKey("gX", 0, -kInf, kInf, "x"));
  for (const char* value : {"0.1", "1e-300", "123456789.123456789", "-2.5e17", "1e+20"}) {
    RawProperties raw;
    applyOverrides(raw, {std::string("gX=") + value});
    const Config config = validate(schema, raw);
    const Config again =
        validate(schema, parsePropertiesText(config.toProperties(schema), "p", "."));
    EXPECT_EQ(again.getReal("gX"), config.getReal("gX")) << value;
  }
}

}  // namespace
}  // namespace swarmsim
