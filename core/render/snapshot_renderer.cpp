#include "render/snapshot_renderer.h"

#include <SDL.h>

#include <cstdlib>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <system_error>

#include "image/png_file.h"
#include "render/raster.h"
#include "swarmsim/output.h"
#include "swarmsim/config.h"

namespace swarmsim {

namespace {

constexpr uint32_t kOpaque = 0xFF000000u;
constexpr float kDegToRad = std::numbers::pi_v<float> / 180.0f;

PixelView viewOf(SDL_Surface* surface) {
  return PixelView{static_cast<uint32_t*>(surface->pixels), surface->w, surface->h,
                   surface->pitch / 4};
}

// scales each colour channel to 5/8 of its brightness, keeps alpha
uint32_t darker(uint32_t colour) {
  uint32_t result = colour & kOpaque;
  for (int shift = 0; shift < 24; shift += 8)
    result |= (((colour >> shift) & 0xFFu) * 5 / 8) << shift;
  return result;
}

SDL_Surface* newSurface(int width, int height) {
  SDL_Surface* surface =
      SDL_CreateRGBSurfaceWithFormat(0, width, height, 32, SDL_PIXELFORMAT_ARGB8888);
  if (!surface)
    throw std::runtime_error(std::string("snapshot: cannot create a ") + std::to_string(width) +
                             "x" + std::to_string(height) + " surface: " + SDL_GetError());
  return surface;
}

}  // namespace

uint32_t tokenColour(int type, bool positive) {
  constexpr int paletteSize = static_cast<int>(std::size(kTokenPalette));
  const uint32_t full = kTokenPalette[((type % paletteSize) + paletteSize) % paletteSize];
  return positive ? full : darker(full);
}

uint32_t rayColour(HitKind kind) {
  switch (kind) {
    case HitKind::Wall:
      return 0xFFE08000;
    case HitKind::Robot:
      return 0xFFC000C0;
    case HitKind::Token:
      return 0xFF00A0A0;
    case HitKind::Nothing:
      break;
  }
  return 0xFFC8C8C8;
}

void SnapshotRenderer::SurfaceDeleter::operator()(SDL_Surface* surface) const {
  SDL_FreeSurface(surface);
}

SnapshotRenderer::SnapshotRenderer(const Arena& arena, const std::filesystem::path& backgroundImage)
    : width_(arena.width()), height_(arena.height()) {
  // headless: everything is drawn on software surfaces, which need no video subsystem and no
  // display; should anything in SDL start video, it gets the dummy driver unless the user
  // chose one
  ::setenv("SDL_VIDEODRIVER", "dummy", 0);
  base_.reset(newSurface(width_, height_));
  image_.reset(newSurface(width_, height_));
  SDL_FillRect(base_.get(), nullptr, kBackgroundColour);

  // the background image, converted and scaled to the arena, alpha forced opaque
  if (!backgroundImage.empty()) {
    // (any size: it is scaled to the arena; checked against it before the run by checkImage)
    RgbaImage decoded = readPngAnySize(backgroundImage);
    SurfacePtr loaded(SDL_CreateRGBSurfaceWithFormatFrom(decoded.rgba.data(), decoded.width,
                                                         decoded.height, 32, decoded.width * 4,
                                                         SDL_PIXELFORMAT_RGBA32));
    if (!loaded)
      throw std::runtime_error("snapshot: cannot wrap the background image: " +
                               std::string(SDL_GetError()));
    SurfacePtr converted(SDL_ConvertSurfaceFormat(loaded.get(), SDL_PIXELFORMAT_ARGB8888, 0));
    if (!converted)
      throw std::runtime_error("snapshot: cannot convert the background image: " +
                               std::string(SDL_GetError()));
    SDL_SetSurfaceBlendMode(converted.get(), SDL_BLENDMODE_NONE);
    if (SDL_BlitScaled(converted.get(), nullptr, base_.get(), nullptr) != 0)
      throw std::runtime_error(std::string("snapshot: cannot draw background: ") + SDL_GetError());
    PixelView view = viewOf(base_.get());
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) view.set(x, y, view.get(x, y) | kOpaque);
  }

  // walls on top
  PixelView view = viewOf(base_.get());
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      if (arena.wall(x, y)) view.set(x, y, kWallColour);
}

SnapshotRenderer::~SnapshotRenderer() = default;

void SnapshotRenderer::render(const SnapshotScene& scene) {
  if (SDL_BlitSurface(base_.get(), nullptr, image_.get(), nullptr) != 0)
    throw std::runtime_error(std::string("snapshot: cannot copy base image: ") + SDL_GetError());
  drawTokens(scene);
  drawRays(scene);
  drawRobots(scene);
  drawCarried(scene);
}

void SnapshotRenderer::drawCarried(const SnapshotScene& scene) {
  PixelView view = viewOf(image_.get());
  const float r = 1.5f * scene.tokenRadius;
  for (size_t j = 0; j < scene.tokenCarrier.size() && j < scene.tokenX.size(); ++j) {
    if (scene.tokenCarrier[j] < 0) continue;
    const int type = scene.tokenType[j];
    const bool positive = type >= 0 && static_cast<size_t>(type) < scene.typePositive.size() &&
                          scene.typePositive[type] != 0;
    fillDisc(view, scene.tokenX[j], scene.tokenY[j], r, tokenColour(type, positive));
    drawRing(view, scene.tokenX[j], scene.tokenY[j], r, 1.0f, kTokenRingColour);
  }
}

void SnapshotRenderer::drawTokens(const SnapshotScene& scene) {
  PixelView view = viewOf(image_.get());
  const float ring = std::min(1.0f, scene.tokenRadius - 1.0f);
  for (size_t j = 0; j < scene.tokenX.size(); ++j) {
    if (!scene.tokenAlive.empty() && !scene.tokenAlive[j]) continue;
    const int type = scene.tokenType[j];
    const bool positive = type >= 0 && static_cast<size_t>(type) < scene.typePositive.size() &&
                          scene.typePositive[type] != 0;
    // a negative token: darker fill and a dark ring (kept off the centre pixel)
    fillDisc(view, scene.tokenX[j], scene.tokenY[j], scene.tokenRadius,
             tokenColour(type, positive));
    if (!positive && ring > 0)
      drawRing(view, scene.tokenX[j], scene.tokenY[j], scene.tokenRadius, ring, kTokenRingColour);
  }
}

void SnapshotRenderer::drawRays(const SnapshotScene& scene) {
  const size_t perRobot = scene.raySpecs.size();
  if (perRobot == 0) return;
  PixelView view = viewOf(image_.get());
  const size_t robots = std::min(scene.robotX.size(), scene.rayHits.size() / perRobot);
  for (size_t i = 0; i < robots; ++i) {
    const float heading = scene.robotHeadingDeg[i] * kDegToRad;
    const float c = std::cos(heading), s = std::sin(heading);
    for (size_t k = 0; k < perRobot; ++k) {
      // origin in the robot frame (forward along the heading, lateral at +90 degrees)
      const RaySpec& spec = scene.raySpecs[k];
      const float ox = scene.robotX[i] + spec.forward * c - spec.lateral * s;
      const float oy = scene.robotY[i] + spec.forward * s + spec.lateral * c;
      const float angle = heading + spec.angleDeg * kDegToRad;
      const RayHit& hit = scene.rayHits[i * perRobot + k];
      drawLine(view, ox, oy, ox + hit.distance * std::cos(angle),
               oy + hit.distance * std::sin(angle), rayColour(hit.kind));
    }
  }
}

void SnapshotRenderer::drawRobots(const SnapshotScene& scene) {
  PixelView view = viewOf(image_.get());
  const float r = scene.robotRadius;
  for (size_t i = 0; i < scene.robotX.size(); ++i) {
    const float x = scene.robotX[i], y = scene.robotY[i];
    const bool active = scene.robotStatus.empty() || scene.robotStatus[i] == RobotStatus::Active;
    // body: filled with a rim when active, a hollow ring when stopped
    if (active) {
      const uint32_t fill =
          scene.robotColour.empty() ? kRobotActiveColour : kOpaque | scene.robotColour[i];
      fillDisc(view, x, y, r, fill);
      drawRing(view, x, y, r, 1.5f, kRobotOutlineColour);
    } else {
      drawRing(view, x, y, r, 2.0f, kRobotStoppedColour);
    }
    // heading line from a third of the radius to the rim
    const float heading = scene.robotHeadingDeg[i] * kDegToRad;
    const float c = std::cos(heading), s = std::sin(heading);
    const uint32_t lineColour = active ? kRobotHeadingColour : kRobotStoppedColour;
    drawLine(view, x + c * r / 3.0f, y + s * r / 3.0f, x + c * (r - 1.0f), y + s * (r - 1.0f),
             lineColour);
  }
}

void SnapshotRenderer::savePng(const std::filesystem::path& path) const {
  // encoded in memory, then written like every run file: a temporary name, every write
  // checked, fsync, rename last
  const std::string png = encodePng(static_cast<const uint32_t*>(image_->pixels), width_,
                                    height_, image_->pitch / 4);
  writeFileAtomic(path, png);
}

uint32_t SnapshotRenderer::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_)
    throw std::out_of_range("snapshot pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                            ") outside the " + std::to_string(width_) + "x" +
                            std::to_string(height_) + " image");
  return viewOf(image_.get()).get(x, y);
}

}  // namespace swarmsim
