// schema_test.cpp — declaration helpers, declaring twice, unsound declarations, did-you-mean.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "config/edit_distance.h"
#include "swarmsim/config.h"

namespace swarmsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(KeyHelpers, DefaultsBecomeText) {
  const KeyDecl maxIt = intKey("gMaxIt", 1000, 1, 1e12, "iterations to run");
  EXPECT_EQ(maxIt.type, ValueType::Int);
  EXPECT_EQ(maxIt.defaultText.value(), "1000");
  EXPECT_EQ(maxIt.min, 1);
  EXPECT_EQ(maxIt.max, 1e12);
  EXPECT_EQ(maxIt.doc, "iterations to run");
  EXPECT_EQ(realKey("gR", 0.1, 0, 1, "").defaultText.value(), "0.1");
  EXPECT_EQ(boolKey("gB", false, "").defaultText.value(), "false");
  EXPECT_EQ(boolKey("gB", true, "").defaultText.value(), "true");
  EXPECT_EQ(choiceKey("gC", "il", {"baseline", "il"}, "").choices.size(), 2u);
  EXPECT_EQ(pathKey("gP", "data/a.png", "").type, ValueType::Path);
  EXPECT_FALSE(intKey("gReq", std::nullopt, 0, 1, "").defaultText.has_value());
}

TEST(ValueTypeName, Names) {
  EXPECT_STREQ(valueTypeName(ValueType::Int), "int");
  EXPECT_STREQ(valueTypeName(ValueType::Real), "real");
  EXPECT_STREQ(valueTypeName(ValueType::Bool), "bool");
  EXPECT_STREQ(valueTypeName(ValueType::String), "string");
  EXPECT_STREQ(valueTypeName(ValueType::Choice), "choice");
  EXPECT_STREQ(valueTypeName(ValueType::Path), "path");
}

TEST(Schema, AddAndFind) {
  Schema schema;
  schema.add({intKey("gA", 1, 0, 10, "a"), boolKey("gB", true, "b")});
  ASSERT_NE(schema.find("gA"), nullptr);
  EXPECT_EQ(schema.find("gA")->doc, "a");
  EXPECT_EQ(schema.find("gB")->type, ValueType::Bool);
  EXPECT_EQ(schema.find("gC"), nullptr);
  EXPECT_EQ(schema.find("ga"), nullptr);  // names are case-sensitive
  ASSERT_EQ(schema.keys().size(), 2u);
  EXPECT_EQ(schema.keys()[1].name, "gB");
}

TEST(Schema, DeclaringAKeyTwiceThrows) {
  Schema schema;
  schema.add(intKey("gA", 1, 0, 10, "a"));
  EXPECT_THROW(schema.add(realKey("gA", 1, 0, 10, "again")), std::logic_error);
  EXPECT_EQ(schema.keys().size(), 1u);
}

TEST(Schema, UnsoundDeclarationsThrow) {
  Schema schema;
  EXPECT_THROW(schema.add(intKey("9bad", 1, 0, 10, "")), std::logic_error);
  EXPECT_THROW(schema.add(intKey("gA", 1, 10, 0, "")), std::logic_error);   // min > max
  EXPECT_THROW(schema.add(intKey("gA", 50, 0, 10, "")), std::logic_error);  // default out of range
  EXPECT_THROW(schema.add(choiceKey("gC", "x", {}, "")), std::logic_error);
  EXPECT_THROW(schema.add(choiceKey("gC", "z", {"x", "y"}, "")), std::logic_error);
  EXPECT_THROW(schema.add(choiceKey("gC", "x", {"x", "has # hash"}, "")), std::logic_error);
  EXPECT_THROW(schema.add(stringKey("gS", "a # b", "")), std::logic_error);
  EXPECT_THROW(schema.add(stringKey("gS", " padded", "")), std::logic_error);
  EXPECT_THROW(schema.add(boolKey("gB", true, "two\nlines")), std::logic_error);
  EXPECT_THROW(schema.add(realKey("gR", std::numeric_limits<double>::quiet_NaN(), -kInf, kInf, "")),
               std::logic_error);
  const ValueCheck neverFine = [](const std::string&) { return std::string("never fine"); };
  EXPECT_THROW(schema.add(stringKey("gS", "x", "", neverFine)), std::logic_error);
  EXPECT_TRUE(schema.keys().empty());
}

TEST(EditDistance, WorkedByHand) {
  // kitten -> sitten (substitute) -> sittin (substitute) -> sitting (insert): 3
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  // one deletion
  EXPECT_EQ(editDistance("gSensorRang", "gSensorRange"), 1u);
  // one swap of adjacent letters (plain Levenshtein would say 2)
  EXPECT_EQ(editDistance("gMaxTI", "gMaxIT"), 1u);
  // case is ignored
  EXPECT_EQ(editDistance("GMAXIT", "gMaxIt"), 0u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("abc", ""), 3u);
  // ca -> abc: optimal string alignment gives 3 (no edit of a swapped pair)
  EXPECT_EQ(editDistance("ca", "abc"), 3u);
}

TEST(Schema, ClosestKey) {
  Schema schema;
  schema.add({realKey("gSensorRange", 64, 1, 1000, "ray length"),
              intKey("gMaxIt", 1000, 1, 1e12, "iterations"),
              intKey("gNbRobots", 100, 1, 10000, "robots")});
  EXPECT_EQ(schema.closest("gSensorRang"), "gSensorRange");
  EXPECT_EQ(schema.closest("gsensorrange"), "gSensorRange");
  EXPECT_EQ(schema.closest("gMaxIT"), "gMaxIt");
  EXPECT_EQ(schema.closest("gMaxItt"), "gMaxIt");
  // "gMax" is 2 deletions from gMaxIt: allowed is max(2, 4/3) = 2
  EXPECT_EQ(schema.closest("gMax"), "gMaxIt");
  // "gNbRobotsXYZ" (12 letters) is 3 insertions from gNbRobots: allowed is max(2, 12/3) = 4
  EXPECT_EQ(schema.closest("gNbRobotsXYZ"), "gNbRobots");
  // "gNbRob" (6 letters) is 3 deletions away: allowed is max(2, 6/3) = 2
  EXPECT_EQ(schema.closest("gNbRob"), "");
  EXPECT_EQ(schema.closest("somethingElse"), "");
  EXPECT_EQ(Schema().closest("gMaxIt"), "");
}

}  // namespace
}  // namespace swarmsim
