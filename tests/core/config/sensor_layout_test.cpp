// sensor_layout_test.cpp — the "forward,lateral,angle; ..." ray layout text.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "swarmsim/sensors.h"

namespace swarmsim {
namespace {

// the std::invalid_argument message of parsing TEXT, or "<no error>"
std::string layoutError(const std::string& text) {
  try {
    parseSensorLayout(text);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "<no error>";
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

TEST(SensorLayout, DefaultLayoutHasEightRays) {
  const std::vector<RaySpec> rays = parseSensorLayout(kDefaultSensorLayout);
  ASSERT_EQ(rays.size(), 8u);
  EXPECT_EQ(rays[0].forward, 0.0f);
  EXPECT_EQ(rays[0].lateral, -8.0f);
  EXPECT_EQ(rays[0].angleDeg, 0.0f);
  EXPECT_EQ(rays[3].lateral, 8.0f);
  EXPECT_EQ(rays[3].angleDeg, 180.0f);
  EXPECT_EQ(rays[4].angleDeg, -90.0f);
  EXPECT_EQ(rays[7].angleDeg, 90.0f);
}

TEST(SensorLayout, WhitespaceAndSignsAndDecimals) {
  const std::vector<RaySpec> rays = parseSensorLayout("  1.5 ,\t-2 , +45 ;\n 3,0,-0.25  ");
  ASSERT_EQ(rays.size(), 2u);
  EXPECT_EQ(rays[0].forward, 1.5f);
  EXPECT_EQ(rays[0].lateral, -2.0f);
  EXPECT_EQ(rays[0].angleDeg, 45.0f);
  EXPECT_EQ(rays[1].forward, 3.0f);
  EXPECT_EQ(rays[1].angleDeg, -0.25f);
}

TEST(SensorLayout, FormatAndParseBack) {
  EXPECT_EQ(formatSensorLayout(parseSensorLayout(kDefaultSensorLayout)), kDefaultSensorLayout);
  const std::vector<RaySpec> rays{{0.1f, -3.75f, 12.5f}, {-0.0f, 1e-3f, 359.9f}};
  const std::string text = formatSensorLayout(rays);
  EXPECT_EQ(text, "0.1,-3.75,12.5; 0,0.001,359.9");
  const std::vector<RaySpec> back = parseSensorLayout(text);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].forward, rays[0].forward);
  EXPECT_EQ(back[1].lateral, rays[1].lateral);
  EXPECT_EQ(back[1].angleDeg, rays[1].angleDeg);
  EXPECT_EQ(formatSensorLayout({}), "");
}

TEST(SensorLayout, EmptyLayout) {
  EXPECT_CONTAINS(layoutError(""), "sensor layout is empty; expected 'forward,lateral,angle'");
  EXPECT_CONTAINS(layoutError("  \t "), "sensor layout is empty");
}

TEST(SensorLayout, EmptyRay) {
  EXPECT_CONTAINS(layoutError("0,0,0;;0,0,90"), "ray 2 is empty");
  EXPECT_CONTAINS(layoutError("0,0,0; "), "ray 2 is empty");
}

TEST(SensorLayout, WrongCountOfNumbers) {
  EXPECT_CONTAINS(layoutError("0,0"), "ray 1 has 2 numbers; expected 'forward,lateral,angle'");
  EXPECT_CONTAINS(layoutError("0,0,0; 1,2,3,4"), "ray 2 has 4 numbers");
}

TEST(SensorLayout, MalformedNumbers) {
  EXPECT_CONTAINS(layoutError("0,abc,0"), "ray 1: 'abc' is not a number; expected");
  EXPECT_CONTAINS(layoutError("0,0,0; 0,0,9x"), "ray 2: '9x' is not a number");
  EXPECT_CONTAINS(layoutError("0,,0"), "ray 1: '' is not a number");
  EXPECT_CONTAINS(layoutError("0,0,nan"), "'nan' is not a number");
  EXPECT_CONTAINS(layoutError("0,0,1e39"), "'1e39' is not a number");
}

TEST(HitKindName, Names) {
  EXPECT_STREQ(hitKindName(HitKind::Nothing), "nothing");
  EXPECT_STREQ(hitKindName(HitKind::Wall), "wall");
  EXPECT_STREQ(hitKindName(HitKind::Robot), "robot");
  EXPECT_STREQ(hitKindName(HitKind::Token), "token");
}

}  // namespace
}  // namespace swarmsim
