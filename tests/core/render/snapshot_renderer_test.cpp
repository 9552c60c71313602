#include "render/snapshot_renderer.h"

#include <SDL.h>
#include <SDL_image.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "render/raster.h"
#include "swarmsim/config.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

constexpr int kSize = 1024;

// a fresh folder under the system temp dir, removed afterwards
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("swarmsim_render_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// a square arena with an 8 px border wall and a 100x20 block at (400, 600)
Arena squareArena() {
  std::vector<uint8_t> walls(static_cast<size_t>(kSize) * kSize, 0);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const bool border = x < 8 || y < 8 || x >= kSize - 8 || y >= kSize - 8;
      const bool block = x >= 400 && x < 500 && y >= 600 && y < 620;
      if (border || block) walls[static_cast<size_t>(y) * kSize + x] = 1;
    }
  return Arena::fromWalls(kSize, kSize, std::move(walls));
}

struct SurfaceFree {
  void operator()(SDL_Surface* surface) const { SDL_FreeSurface(surface); }
};
using Surface = std::unique_ptr<SDL_Surface, SurfaceFree>;

// loads a PNG back as ARGB8888
Surface loadArgb(const fs::path& file) {
  Surface loaded(IMG_Load(file.c_str()));
  if (!loaded) return nullptr;
  return Surface(SDL_ConvertSurfaceFormat(loaded.get(), SDL_PIXELFORMAT_ARGB8888, 0));
}

uint32_t pixelOf(const SDL_Surface* surface, int x, int y) {
  const auto* row = static_cast<const uint8_t*>(surface->pixels) + y * surface->pitch;
  return reinterpret_cast<const uint32_t*>(row)[x];
}

// the scene every test draws: two robots, four tokens, one robot's rays
struct Scene {
  std::vector<float> robotX{300.5f, 700.5f}, robotY{300.5f, 300.5f}, robotHeading{0.0f, 90.0f};
  std::vector<RobotStatus> robotStatus{RobotStatus::Active, RobotStatus::Stopped};
  std::vector<float> tokenX{100.5f, 200.5f, 150.5f, 250.5f};
  std::vector<float> tokenY{800.5f, 800.5f, 900.5f, 900.5f};
  std::vector<int32_t> tokenType{0, 1, 0, 2};
  std::vector<uint8_t> tokenAlive{1, 1, 0, 1};
  std::vector<uint8_t> typePositive{1, 0, 0};
  // one ray straight ahead from the first robot's centre, hitting a wall 150 px away
  std::vector<RaySpec> raySpecs{{0.0f, 0.0f, 0.0f}};
  std::vector<RayHit> rayHits{{150.0f, HitKind::Wall, -1, -1}, {196.0f, HitKind::Nothing, -1, -1}};

  SnapshotScene view(bool withRays) const {
    SnapshotScene scene;
    scene.robotX = robotX;
    scene.robotY = robotY;
    scene.robotHeadingDeg = robotHeading;
    scene.robotStatus = robotStatus;
    scene.tokenX = tokenX;
    scene.tokenY = tokenY;
    scene.tokenType = tokenType;
    scene.tokenAlive = tokenAlive;
    scene.typePositive = typePositive;
    if (withRays) {
      scene.raySpecs = raySpecs;
      scene.rayHits = rayHits;
    }
    return scene;
  }
};

TEST(TokenColour, TypesAndSignsAreDistinct) {
  std::set<uint32_t> colours;
  for (int type = 0; type < 8; ++type) {
    colours.insert(tokenColour(type, true));
    colours.insert(tokenColour(type, false));
  }
  EXPECT_EQ(colours.size(), 16u);
  EXPECT_EQ(tokenColour(0, true), kTokenPalette[0]);
  EXPECT_EQ(tokenColour(9, false), tokenColour(1, false));
  EXPECT_NE(tokenColour(0, true), kBackgroundColour);
  EXPECT_NE(tokenColour(1, false), kWallColour);
}

TEST(SnapshotRenderer, DrawsArenaTokensRobotsInMemory) {
  SnapshotRenderer renderer(squareArena(), {});
  Scene scene;
  renderer.render(scene.view(false));
  EXPECT_EQ(renderer.width(), kSize);
  EXPECT_EQ(renderer.height(), kSize);
  // walls and floor
  EXPECT_EQ(renderer.pixel(0, 0), kWallColour);
  EXPECT_EQ(renderer.pixel(450, 610), kWallColour);
  EXPECT_EQ(renderer.pixel(512, 100), kBackgroundColour);
  // positive token 0 (type 0), negative token 1 (type 1) with its ring, dead token 2 absent
  EXPECT_EQ(renderer.pixel(100, 800), tokenColour(0, true));
  EXPECT_EQ(renderer.pixel(200, 800), tokenColour(1, false));
  EXPECT_EQ(renderer.pixel(204, 800), kTokenRingColour);
  EXPECT_EQ(renderer.pixel(150, 900), kBackgroundColour);
  EXPECT_EQ(renderer.pixel(250, 900), tokenColour(2, false));
  // active robot: filled centre, heading line ahead of it; stopped robot: hollow
  EXPECT_EQ(renderer.pixel(300, 300), kRobotActiveColour);
  EXPECT_EQ(renderer.pixel(310, 300), kRobotHeadingColour);
  EXPECT_EQ(renderer.pixel(300, 310), kRobotActiveColour);
  EXPECT_EQ(renderer.pixel(700, 300), kBackgroundColour);
  EXPECT_EQ(renderer.pixel(715, 300), kRobotStoppedColour);
  EXPECT_THROW(renderer.pixel(kSize, 0), std::out_of_range);
}

TEST(SnapshotRenderer, RobotsTakeTheirColoursAndCarriedTokensLieOnThem) {
  SnapshotRenderer renderer(squareArena(), {});
  Scene scene;
  SnapshotScene view = scene.view(false);
  // the active robot in 0x123456; token 2 (type 0, off the floor) carried by it: a disc of
  // 1.5 token radii (6 px) on its centre, ringed; the body around it in the robot's colour
  const std::vector<uint32_t> colours{0x123456, 0xABCDEF};
  const std::vector<int32_t> carriers{-1, -1, 0, -1};
  scene.tokenX[2] = scene.robotX[0];
  scene.tokenY[2] = scene.robotY[0];
  view.robotColour = colours;
  view.tokenCarrier = carriers;
  renderer.render(view);
  EXPECT_EQ(renderer.pixel(300, 300), tokenColour(0, true));
  EXPECT_EQ(renderer.pixel(300, 310), 0xFF123456u);
  // (a stopped robot stays a grey ring whatever its colour)
  EXPECT_EQ(renderer.pixel(715, 300), kRobotStoppedColour);
  // without carriers the robot's centre is its colour
  view.tokenCarrier = {};
  renderer.render(view);
  EXPECT_EQ(renderer.pixel(300, 300), 0xFF123456u);
}

TEST(SnapshotRenderer, RaysAreDrawnToTheHitOnly) {
  SnapshotRenderer renderer(squareArena(), {});
  Scene scene;
  renderer.render(scene.view(false));
  EXPECT_EQ(renderer.pixel(400, 300), kBackgroundColour);
  renderer.render(scene.view(true));
  // the first robot's ray runs 150 px to the right; beyond it the floor is untouched
  EXPECT_EQ(renderer.pixel(400, 300), rayColour(HitKind::Wall));
  EXPECT_EQ(renderer.pixel(450, 300), rayColour(HitKind::Wall));
  EXPECT_EQ(renderer.pixel(455, 300), kBackgroundColour);
  // the stopped robot's ray points down (heading 90) and hit nothing
  EXPECT_EQ(renderer.pixel(700, 450), rayColour(HitKind::Nothing));
  // robots are drawn over their rays
  EXPECT_EQ(renderer.pixel(300, 300), kRobotActiveColour);
}

TEST(SnapshotRenderer, SavesARealPngThatReadsBack) {
  TempDir dir("save");
  SnapshotRenderer renderer(squareArena(), {});
  Scene scene;
  renderer.render(scene.view(true));
  const fs::path file = dir.path() / "snapshot_000001.png";
  renderer.savePng(file);
  // only the final file is left, no temporary
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);

  Surface image = loadArgb(file);
  ASSERT_TRUE(image) << IMG_GetError();
  EXPECT_EQ(image->w, kSize);
  EXPECT_EQ(image->h, kSize);
  EXPECT_EQ(pixelOf(image.get(), 100, 800), tokenColour(0, true));
  EXPECT_EQ(pixelOf(image.get(), 200, 800), tokenColour(1, false));
  EXPECT_EQ(pixelOf(image.get(), 3, 512), kWallColour);
  EXPECT_EQ(pixelOf(image.get(), 300, 300), kRobotActiveColour);
  EXPECT_EQ(pixelOf(image.get(), 512, 100), kBackgroundColour);
}

TEST(SnapshotRenderer, SaveIntoAMissingFolderThrows) {
  SnapshotRenderer renderer(squareArena(), {});
  renderer.render(SnapshotScene{});
  TempDir dir("missing");
  EXPECT_THROW(renderer.savePng(dir.path() / "no_such_folder" / "x.png"), std::runtime_error);
}

TEST(SnapshotRenderer, BackgroundImageIsScaledUnderTheWalls) {
  TempDir dir("background");
  // a 64x64 solid background, saved as PNG
  constexpr uint32_t kSand = 0xFFD2B48C;
  Surface small(SDL_CreateRGBSurfaceWithFormat(0, 64, 64, 32, SDL_PIXELFORMAT_ARGB8888));
  ASSERT_TRUE(small);
  SDL_FillRect(small.get(), nullptr, kSand);
  const fs::path background = dir.path() / "background.png";
  ASSERT_EQ(IMG_SavePNG(small.get(), background.c_str()), 0) << IMG_GetError();

  SnapshotRenderer renderer(squareArena(), background);
  renderer.render(SnapshotScene{});
  EXPECT_EQ(renderer.pixel(512, 100), kSand);
  EXPECT_EQ(renderer.pixel(1000, 1000), kSand);
  EXPECT_EQ(renderer.pixel(1020, 1020), kWallColour);
}

TEST(SnapshotRenderer, MissingBackgroundImageIsAConfigError) {
  EXPECT_THROW(SnapshotRenderer(squareArena(), "/nonexistent/background.png"), ConfigError);
}

TEST(Raster, TinyDiscStillCoversItsCentrePixel) {
  std::vector<uint32_t> pixels(16, 0);
  PixelView view{pixels.data(), 4, 4, 4};
  fillDisc(view, 2.9f, 1.1f, 0.1f, 7);
  EXPECT_EQ(view.get(2, 1), 7u);
  EXPECT_EQ(std::count(pixels.begin(), pixels.end(), 7u), 1);
}

TEST(Raster, LineIncludesBothEndsAndClips) {
  std::vector<uint32_t> pixels(100, 0);
  PixelView view{pixels.data(), 10, 10, 10};
  drawLine(view, 1.5f, 1.5f, 8.5f, 5.5f, 3);
  EXPECT_EQ(view.get(1, 1), 3u);
  EXPECT_EQ(view.get(8, 5), 3u);
  // a line leaving the buffer writes only inside it
  drawLine(view, -50.0f, 0.5f, 50.0f, 0.5f, 4);
  EXPECT_EQ(std::count(pixels.begin(), pixels.end(), 4u), 10);
  // a huge segment is clipped before stepping; one fully outside draws nothing
  drawLine(view, -1e30f, 5.5f, 1e30f, 5.5f, 6);
  EXPECT_EQ(std::count(pixels.begin(), pixels.end(), 6u), 10);
  drawLine(view, -5.0f, -5.0f, 20.0f, -1.0f, 8);
  EXPECT_EQ(std::count(pixels.begin(), pixels.end(), 8u), 0);
}

TEST(Raster, RingLeavesItsInsideAlone) {
  std::vector<uint32_t> pixels(400, 0);
  PixelView view{pixels.data(), 20, 20, 20};
  drawRing(view, 10.0f, 10.0f, 6.0f, 1.5f, 5);
  EXPECT_EQ(view.get(10, 10), 0u);
  EXPECT_EQ(view.get(15, 10), 5u);
  EXPECT_EQ(view.get(17, 10), 0u);
}

}  // namespace
}  // namespace swarmsim
