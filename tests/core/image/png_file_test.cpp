// png_file_test.cpp — PNGs read as SDL2_image reads them, libpng silent, round trips exact.
#include "image/png_file.h"

#include <SDL.h>
#include <SDL_image.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "swarmsim/config.h"
#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

// a fresh folder, removed at the end of the test
struct PngDir {
  fs::path path = fs::temp_directory_path() / ("swarmsim_png_test_" + std::to_string(getpid()));
  PngDir() { fs::create_directories(path); }
  ~PngDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// the pixels of FILE as SDL2_image reads them, converted to RGBA bytes
std::vector<uint8_t> sdlPixels(const fs::path& file, int& width, int& height) {
  SDL_Surface* loaded = IMG_Load(file.c_str());
  if (!loaded) return {};
  SDL_Surface* rgba = SDL_ConvertSurfaceFormat(loaded, SDL_PIXELFORMAT_RGBA32, 0);
  SDL_FreeSurface(loaded);
  width = rgba->w;
  height = rgba->h;
  std::vector<uint8_t> pixels;
  for (int y = 0; y < height; ++y) {
    const auto* row = static_cast<const uint8_t*>(rgba->pixels) + y * rgba->pitch;
    pixels.insert(pixels.end(), row, row + 4 * width);
  }
  SDL_FreeSurface(rgba);
  return pixels;
}

// random pixels in ARGB8888, written as an RGBA PNG by SDL2_image
fs::path writeRandomRgbaPng(const fs::path& file, int width, int height, uint64_t seed) {
  SDL_Surface* surface =
      SDL_CreateRGBSurfaceWithFormat(0, width, height, 32, SDL_PIXELFORMAT_RGBA32);
  Rng rng(seed);
  for (int y = 0; y < height; ++y) {
    auto* row = static_cast<uint8_t*>(surface->pixels) + y * surface->pitch;
    for (int x = 0; x < 4 * width; ++x) row[x] = static_cast<uint8_t>(rng.next());
  }
  IMG_SavePNG(surface, file.c_str());
  SDL_FreeSurface(surface);
  return file;
}

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(PngFile, ReadsEveryArenaAsSdlImageDoes) {
  // (the walls, and so every state hash, come from these pixels)
  PngDir dir;
  std::vector<fs::path> files;
  // (but the 10240 px square, 400 MB as RGBA, twice: the next test reads it row by row)
  for (const auto& entry : fs::directory_iterator(SWARMSIM_SOURCE_DIR "/data")) {
    if (entry.path().extension() == ".png" && entry.path().filename() != "arena_square_10240.png") {
      files.push_back(entry.path());
    }
  }
  files.push_back(writeRandomRgbaPng(dir.path / "random.png", 37, 23, 5));
  ASSERT_GE(files.size(), 4u);
  for (const fs::path& file : files) {
    int width = 0, height = 0;
    const std::vector<uint8_t> expected = sdlPixels(file, width, height);
    ASSERT_FALSE(expected.empty()) << file;
    const RgbaImage image = readPng(file, width, height, "");
    EXPECT_EQ(image.width, width);
    EXPECT_EQ(image.height, height);
    EXPECT_TRUE(image.rgba == expected) << file;
    // and row by row: the same bytes, each row once, top to bottom
    struct Rows {
      std::vector<uint8_t> rgba;
      int width, next = 0;
      bool inOrder = true;
    } rows{{}, width};
    readPngRows(
        file, width, height, "",
        [](void* context, const uint8_t* rgba, int y) {
          Rows& r = *static_cast<Rows*>(context);
          r.inOrder = r.inOrder && y == r.next++;
          r.rgba.insert(r.rgba.end(), rgba, rgba + 4 * r.width);
        },
        &rows);
    EXPECT_TRUE(rows.inOrder) << file;
    EXPECT_EQ(rows.next, height) << file;
    EXPECT_TRUE(rows.rgba == expected) << file;
  }
}

TEST(PngFile, TheLargestArenaReadRowByRow) {
  // data/arena_square_10240.png (1-bit gray): white but for an 8 px black border, in rows of
  // 10240 RGBA pixels, never the whole image at once
  struct Rows {
    int next = 0;
    int64_t wrong = 0;
  } rows;
  readPngRows(
      SWARMSIM_SOURCE_DIR "/data/arena_square_10240.png", 10240, 10240, "",
      [](void* context, const uint8_t* rgba, int y) {
        Rows& r = *static_cast<Rows*>(context);
        r.wrong += y != r.next++ ? 1 : 0;
        for (int x = 0; x < 10240; ++x) {
          const bool border = x < 8 || x >= 10232 || y < 8 || y >= 10232;
          const uint8_t grey = border ? 0 : 255;
          const uint8_t* px = rgba + 4 * x;
          r.wrong += px[0] != grey || px[1] != grey || px[2] != grey || px[3] != 255 ? 1 : 0;
        }
      },
      &rows);
  EXPECT_EQ(rows.next, 10240);
  EXPECT_EQ(rows.wrong, 0);
}

TEST(PngFile, EncodedPixelsReadBackExactly) {
  PngDir dir;
  const int width = 19, height = 11, pitch = 24;
  std::vector<uint32_t> argb(static_cast<size_t>(pitch) * height);
  Rng rng(3);
  for (uint32_t& pixel : argb) pixel = static_cast<uint32_t>(rng.next()) | 0xFF000000u;
  const fs::path file = dir.path / "round.png";
  std::ofstream(file, std::ios::binary) << encodePng(argb.data(), width, height, pitch);
  const RgbaImage image = readPng(file, width, height, "");
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const uint32_t want = argb[static_cast<size_t>(y) * pitch + x];
      const uint8_t* got = image.rgba.data() + 4 * (static_cast<size_t>(y) * width + x);
      EXPECT_EQ(got[0], (want >> 16) & 0xFF);
      EXPECT_EQ(got[1], (want >> 8) & 0xFF);
      EXPECT_EQ(got[2], want & 0xFF);
      EXPECT_EQ(got[3], 0xFF);
    }
  }
}

TEST(PngFile, BrokenPngsAreOneLineAndLibpngPrintsNothing) {
  PngDir dir;
  const std::string good = readBytes(SWARMSIM_SOURCE_DIR "/data/arena_small.png");
  std::string flipped = good;
  flipped[60] = static_cast<char>(flipped[60] ^ 0xFF);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {good.substr(0, good.size() / 2), "corrupt PNG (the file is truncated)"},
      {good.substr(0, 8), "corrupt PNG (the file is truncated)"},
      {flipped, "corrupt PNG ("},
      {"GIF89a" + std::string(40, '\0'), "it looks like a GIF image"},
      {"\xFF\xD8\xFF\xE0" + std::string(40, '\0'), "it looks like a JPEG image"},
      {"", "the file is empty"}};
  // stderr into a file while the images are read: libpng's own handlers would write there
  const fs::path captured = dir.path / "stderr.txt";
  std::fflush(stderr);
  const int saved = ::dup(STDERR_FILENO);
  FILE* sink = std::fopen(captured.c_str(), "w");
  ::dup2(::fileno(sink), STDERR_FILENO);
  std::vector<std::string> messages;
  for (const auto& [bytes, expected] : cases) {
    const fs::path file = dir.path / "broken.png";
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    try {
      readPng(file, 256, 256, "");
      messages.push_back("<no error>");
    } catch (const ConfigError& error) {
      messages.push_back(error.what());
    }
  }
  std::fflush(stderr);
  ::dup2(saved, STDERR_FILENO);
  ::close(saved);
  std::fclose(sink);
  EXPECT_EQ(readBytes(captured), "");
  for (size_t i = 0; i < cases.size(); ++i) {
    EXPECT_NE(messages[i].find(cases[i].second), std::string::npos) << messages[i];
    EXPECT_EQ(messages[i].find('\n'), std::string::npos) << messages[i];
  }
}

TEST(PngFile, TheSizeIsCheckedFromTheHeader) {
  // an arena of 100000 x 100000 px asked for: refused from the header, nothing allocated
  PngDir dir;
  const std::string bytes = readBytes(SWARMSIM_SOURCE_DIR "/data/arena_small.png");
  const fs::path file = dir.path / "huge.png";
  std::ofstream(file, std::ios::binary) << bytes;
  std::string message;
  try {
    readPng(file, 100000, 100000, "");
  } catch (const ConfigError& error) {
    message = error.what();
  }
  EXPECT_NE(message.find("image is 256x256 px, expected 100000x100000"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace swarmsim
