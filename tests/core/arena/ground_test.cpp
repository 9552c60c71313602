// the floor image and its palette: parsing, zones, the checks, and what a robot reads.
#include "arena/ground.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "swarmsim/config.h"
#include "world/world.h"
#include "../world/world_test_util.h"

namespace swarmsim {
namespace {

TEST(GroundPalette, ParsesColoursAndZones) {
  const std::vector<GroundZone> p = parseGroundPalette(" ffffff=0; 2040FF = 1;00ff00=255; ");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].rgb, 0xFFFFFFu);
  EXPECT_EQ(p[0].zone, 0);
  EXPECT_EQ(p[1].rgb, 0x2040FFu);
  EXPECT_EQ(p[1].zone, 1);
  EXPECT_EQ(p[2].zone, 255);
  EXPECT_EQ(formatGroundPalette(p), "ffffff=0; 2040ff=1; 00ff00=255");
  EXPECT_TRUE(parseGroundPalette("").empty());
}

TEST(GroundPalette, RefusesBadEntries) {
  for (const char* bad : {"ffffff", "fffff=0", "gggggg=1", "ffffff=256", "ffffff=-1",
                          "ffffff=0;;000000=1", "ffffff=x"}) {
    EXPECT_THROW(parseGroundPalette(bad), std::invalid_argument) << bad;
  }
  try {
    parseGroundPalette("ffffff=0; FFFFFF=1");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "colour FFFFFF named twice");
  }
}

// a 4 x 2 floor: white but for a blue pixel at (2, 1)
Ground smallFloor(const std::vector<GroundZone>& palette) {
  std::vector<uint32_t> rgb(8, 0xFFFFFF);
  rgb[1 * 4 + 2] = 0x2040FF;
  return Ground::fromPixels(4, 2, std::move(rgb), palette, "floor.png");
}

TEST(Ground, ReadsTheColourAndZoneOfThePixelUnderAPoint) {
  const Ground g = smallFloor(parseGroundPalette("ffffff=0; 2040ff=7"));
  EXPECT_EQ(g.colour(2.0f, 1.0f), 0x2040FFu);
  EXPECT_EQ(g.zone(2.99f, 1.5f), 7);
  EXPECT_EQ(g.zone(1.99f, 1.5f), 0);  // pixel (1, 1)
  EXPECT_EQ(g.zone(3.0f, 1.0f), 0);
  // outside: the nearest edge pixel
  EXPECT_EQ(g.zone(2.5f, 9.0f), 7);
  EXPECT_EQ(g.zone(-3.0f, -3.0f), 0);
  // without a palette every zone is -1, the colour still read
  const Ground plain = smallFloor({});
  EXPECT_EQ(plain.zone(2.5f, 1.5f), -1);
  EXPECT_EQ(plain.colour(2.5f, 1.5f), 0x2040FFu);
}

TEST(Ground, APixelOfNoZoneIsRefusedWithItsPlace) {
  try {
    smallFloor(parseGroundPalette("ffffff=0"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "floor.png: pixel (2, 1) is 2040ff, a colour of no zone of gGroundPalette "
                 "(ffffff=0)");
  }
}

TEST(Ground, ImageOfTheWrongSizeIsRefused) {
  try {
    Ground::load(SWARMSIM_SOURCE_DIR "/data/arena_small.png", 128, 128, {});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("image is 256x256 px, expected 128x128"),
              std::string::npos)
        << e.what();
  }
}

TEST(Ground, EachRobotReadsTheFloorUnderItsCentre) {
  // a 200 px floor whose right half (x >= 100) is zone 1
  std::vector<uint32_t> rgb(200 * 200, 0xFFFFFF);
  for (int y = 0; y < 200; ++y)
    for (int x = 100; x < 200; ++x) rgb[static_cast<size_t>(y) * 200 + x] = 0x00FF00;
  const Ground g =
      Ground::fromPixels(200, 200, std::move(rgb), parseGroundPalette("ffffff=0;00ff00=1"), "f");
  const Arena arena = test::walledSquare(200, 4);
  const WorldParams p = test::smallParams(200, 6, 0);
  World w(p, arena, 3);
  w.setGround(&g);
  w.sense(0, p.robotCount);
  for (int i = 0; i < p.robotCount; ++i) {
    const bool right = w.robots().x[i] >= 100;
    EXPECT_EQ(w.robots().groundZone[i], right ? 1 : 0) << i;
    EXPECT_EQ(w.robots().groundColour[i], right ? 0x00FF00u : 0xFFFFFFu) << i;
  }
}

}  // namespace
}  // namespace swarmsim
