#include "arena/arena.h"

#include <SDL.h>
#include <SDL_image.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "swarmsim/config.h"
#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

// the exact distance from (x, y) to the nearest wall pixel square or the outside of the image
double bruteClearance(const Arena& arena, double x, double y) {
  double best = std::min({x, y, arena.width() - x, arena.height() - y});
  for (int j = 0; j < arena.height(); ++j) {
    for (int i = 0; i < arena.width(); ++i) {
      if (!arena.wall(i, j)) continue;
      const double gx = std::max({0.0, i - x, x - (i + 1)});
      const double gy = std::max({0.0, j - y, y - (j + 1)});
      best = std::min(best, std::hypot(gx, gy));
    }
  }
  return best;
}

// a W x H bitmap with walls at random, about FRACTION of the pixels
Arena randomArena(int width, int height, double fraction, uint64_t seed) {
  Rng rng(seed);
  std::vector<uint8_t> walls(static_cast<size_t>(width) * height);
  for (auto& w : walls) w = rng.uniform() < fraction ? 1 : 0;
  return Arena::fromWalls(width, height, std::move(walls));
}

// a fresh folder for image files, removed at the end of the test
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("swarmsim_arena_test_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// writes an RGBA PNG whose pixel (x, y) is COLOURS[y * width + x] = {r, g, b, a}
void writePng(const fs::path& file, int width, int height,
              const std::vector<std::array<uint8_t, 4>>& colours) {
  SDL_Surface* surface =
      SDL_CreateRGBSurfaceWithFormat(0, width, height, 32, SDL_PIXELFORMAT_RGBA32);
  ASSERT_NE(surface, nullptr) << SDL_GetError();
  for (int y = 0; y < height; ++y) {
    auto* row = static_cast<uint8_t*>(surface->pixels) + y * surface->pitch;
    for (int x = 0; x < width; ++x) {
      std::copy_n(colours[static_cast<size_t>(y) * width + x].begin(), 4, row + 4 * x);
    }
  }
  ASSERT_EQ(IMG_SavePNG(surface, file.c_str()), 0) << IMG_GetError();
  SDL_FreeSurface(surface);
}

// the message of the ConfigError FN throws, or "" when it throws none
template <class F>
std::string configErrorOf(F&& fn) {
  try {
    fn();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Arena, ClearanceMatchesBruteForceWithinOnePixelAndNeverAbove) {
  const Arena arena = randomArena(37, 29, 0.04, 11);
  Rng rng(5);
  double worst = 0;
  for (int k = 0; k < 4000; ++k) {
    const float x = static_cast<float>(rng.uniform() * 37),
                y = static_cast<float>(rng.uniform() * 29);
    const double exact = bruteClearance(arena, x, y);
    const double fast = arena.clearance(x, y);
    ASSERT_LE(fast, exact + 1e-6) << "at " << x << "," << y;
    ASSERT_GE(fast, exact - 1.0) << "at " << x << "," << y;
    worst = std::max(worst, exact - fast);
  }
  // the bound is 2 * sqrt(2)/4 = 0.707 px (nearest half-pixel lattice point)
  EXPECT_LT(worst, 0.71);
}

TEST(Arena, ClearanceIsExactOnTheHalfPixelLattice) {
  // a single wall pixel (5, 5) in an open 100 x 80 image
  std::vector<uint8_t> walls(100 * 80, 0);
  walls[5 * 100 + 5] = 1;
  const Arena arena = Arena::fromWalls(100, 80, walls);
  // (8, 5.5): 2 px right of the square [5, 6] x [5, 6]
  EXPECT_NEAR(arena.clearance(8.0f, 5.5f), 2.0f, 2e-3f);
  // (9, 9): the corner (6, 6) is 3 sqrt(2) away
  EXPECT_NEAR(arena.clearance(9.0f, 9.0f), 3.0f * std::sqrt(2.0f), 2e-3f);
  // (50, 40): the image edge (x = 100 or y = 80) is 40 away, nearer than the pixel
  EXPECT_NEAR(arena.clearance(50.0f, 40.0f), 40.0f, 2e-3f);
  // inside the wall pixel and outside the image: 0
  EXPECT_EQ(arena.clearance(5.5f, 5.5f), 0.0f);
  EXPECT_EQ(arena.clearance(-1.0f, 3.0f), 0.0f);
  EXPECT_EQ(arena.clearance(100.0f, 3.0f), 0.0f);
  EXPECT_EQ(arena.clearance(std::nanf(""), 3.0f), 0.0f);
}

TEST(Arena, StepMapRadiusIsFreeOverTheWholePixel) {
  const Arena arena = randomArena(31, 23, 0.05, 3);
  const uint8_t* steps = arena.stepMap();
  for (int j = 0; j < arena.height(); ++j) {
    for (int i = 0; i < arena.width(); ++i) {
      const int step = steps[j * arena.width() + i];
      ASSERT_EQ(step == 0, arena.wall(i, j));
      if (step == 0) continue;
      // every corner and the centre of the pixel is at least step - 1 from any wall
      for (const auto& [x, y] :
           {std::pair{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}, {0.5, 0.5}}) {
        ASSERT_GE(bruteClearance(arena, i + x, j + y), step - 1) << i << "," << j;
      }
    }
  }
}

TEST(Arena, BlockStepIsTheSmallestPixelStepOfItsBlock) {
  // 70 x 50: the last block column and row are cut by the image edge
  const Arena arena = randomArena(70, 50, 0.002, 8);
  const int size = Arena::kBlockSize;
  for (int by = 0; by * size < arena.height(); ++by) {
    for (int bx = 0; bx * size < arena.width(); ++bx) {
      int least = 255;
      for (int j = by * size; j < std::min(arena.height(), (by + 1) * size); ++j)
        for (int i = bx * size; i < std::min(arena.width(), (bx + 1) * size); ++i)
          least = std::min<int>(least, arena.stepMap()[j * arena.width() + i]);
      ASSERT_EQ(arena.blockStepMap()[by * arena.blocksX() + bx], least) << bx << "," << by;
    }
  }
}

TEST(Arena, ClearanceAtLeastAgreesWithClearanceEverywhere) {
  // open space (the block map answers) and cluttered space (the lattice answers)
  for (const double fraction : {0.0005, 0.02}) {
    const Arena arena = randomArena(200, 150, fraction, 21);
    Rng rng(4);
    int fromBlocks = 0;
    for (int k = 0; k < 40000; ++k) {
      const float x = static_cast<float>(rng.uniform(-2, 202)), y = static_cast<float>(rng.uniform(-2, 152));
      const float r = static_cast<float>(rng.uniform(0, 40));
      const bool fast = arena.clearanceAtLeast(x, y, r);
      ASSERT_EQ(fast, arena.clearance(x, y) >= r) << x << "," << y << " r " << r;
      fromBlocks += fast ? 1 : 0;
    }
    EXPECT_GT(fromBlocks, 1000);
  }
}

TEST(Arena, LoadsTheSmallArenaWithItsBorder) {
  const Arena arena = Arena::load(fs::path(SWARMSIM_SOURCE_DIR) / "data/arena_small.png", 256, 256);
  ASSERT_EQ(arena.width(), 256);
  ASSERT_EQ(arena.height(), 256);
  // 8 px of wall on every side, free inside
  EXPECT_TRUE(arena.wall(0, 0));
  EXPECT_TRUE(arena.wall(7, 100));
  EXPECT_FALSE(arena.wall(8, 100));
  EXPECT_FALSE(arena.wall(247, 247));
  EXPECT_TRUE(arena.wall(248, 100));
  EXPECT_TRUE(arena.wall(100, 255));
  // the centre (128, 128) is 120 px from the inner edge of the border (x = 8)
  EXPECT_NEAR(arena.clearance(128.0f, 128.0f), 120.0f, 2e-3f);
}

TEST(Arena, PixelConventionWhiteIsFreeAlphaIgnored) {
  TempDir dir;
  const fs::path file = dir.path / "convention.png";
  // a 3 x 2 image: white, near white (250), one channel 249 / black, red, transparent white
  writePng(file, 3, 2,
           {{255, 255, 255, 255},
            {250, 250, 250, 255},
            {255, 249, 255, 255},
            {0, 0, 0, 255},
            {255, 0, 0, 255},
            {255, 255, 255, 0}});
  const Arena arena = Arena::load(file, 3, 2);
  EXPECT_FALSE(arena.wall(0, 0));
  EXPECT_FALSE(arena.wall(1, 0));
  EXPECT_TRUE(arena.wall(2, 0));
  EXPECT_TRUE(arena.wall(0, 1));
  EXPECT_TRUE(arena.wall(1, 1));
  EXPECT_FALSE(arena.wall(2, 1));
}

TEST(Arena, MissingFileIsAOneLineConfigError) {
  const std::string message =
      configErrorOf([] { Arena::load("/nonexistent/arena.png", 1024, 1024); });
  EXPECT_NE(message.find("/nonexistent/arena.png: no such file"), std::string::npos) << message;
  EXPECT_NE(message.find("1024x1024"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(Arena, WrongSizeNamesBothSizes) {
  const fs::path file = fs::path(SWARMSIM_SOURCE_DIR) / "data/arena_small.png";
  const std::string message = configErrorOf([&] { Arena::load(file, 1024, 1024); });
  EXPECT_EQ(message, file.string() +
                         ": image is 256x256 px, expected 1024x1024 (gScreenWidth x "
                         "gScreenHeight)");
}

TEST(Arena, UnreadableImageIsAConfigError) {
  TempDir dir;
  const fs::path file = dir.path / "garbage.png";
  std::ofstream(file) << "this is not an image\n";
  const std::string message = configErrorOf([&] { Arena::load(file, 4, 4); });
  EXPECT_EQ(message.rfind(file.string() + ": cannot read image: ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(Arena, FromWallsChecksTheBitmapSize) {
  const std::string message =
      configErrorOf([] { Arena::fromWalls(4, 4, std::vector<uint8_t>(15)); });
  EXPECT_NE(message.find("expected 4x4"), std::string::npos) << message;
}

}  // namespace
}  // namespace swarmsim
