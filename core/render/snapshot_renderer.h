// snapshot_renderer.h — headless PNG snapshots of the world, drawn on an SDL2 software surface.
//
// No window and no video subsystem: the renderer draws into a memory surface with a small
// software rasteriser, encodes it with SDL2_image (IMG_SavePNG_RW, in memory) and writes the
// file atomically.
//
// What a snapshot shows, in drawing order:
//   base     the floor (gGroundImageFilename) if one is given, else the background image if
//            one is given (scaled to the arena), else white; every wall pixel of the arena on
//            top in kWallColour
//   tokens   filled discs coloured by type (kTokenPalette, cycled for many types).
//            A token of the type that is currently positive is a disc of the type's full
//            colour. A token of a negative type is a disc of the same hue at 5/8 brightness,
//            outlined by a one-pixel ring of kTokenRingColour. Either way the token's centre pixel
//            is exactly tokenColour(type, positive).
//   rays     optional: one thin line per ray, from its origin to the hit (or to the range),
//            coloured by what it hit (rayColour)
//   robots   discs of the robot radius: an Active robot is filled with its display colour
//            (robotColour, kRobotActiveColour when none is given) with a kRobotOutlineColour
//            rim; a Stopped robot is a hollow kRobotStoppedColour ring. A heading line in
//            kRobotHeadingColour runs from a third of the radius to the rim, so an active
//            robot's centre pixel is exactly its colour.
//   carried  a token a robot carries (tokenCarrier): a disc of its type's colour at 1.5 token
//            radii with a kTokenRingColour ring, on the robot's centre
//
// Colours are 0xAARRGGBB (always opaque), the value pixel() returns.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>

#include "swarmsim/plugin.h"
#include "swarmsim/sensors.h"
#include "arena/arena.h"

struct SDL_Surface;

namespace swarmsim {

inline constexpr uint32_t kBackgroundColour = 0xFFFFFFFF;
inline constexpr uint32_t kWallColour = 0xFF303030;
inline constexpr uint32_t kTokenRingColour = 0xFF101010;
inline constexpr uint32_t kRobotActiveColour = 0xFF2060E0;
inline constexpr uint32_t kRobotOutlineColour = 0xFF0A2050;
inline constexpr uint32_t kRobotStoppedColour = 0xFF909090;
inline constexpr uint32_t kRobotHeadingColour = 0xFFFFFFFF;

// full colours of token types 0, 1, 2, ...; type k uses entry k mod 8
inline constexpr uint32_t kTokenPalette[] = {
    0xFF20B040,  // 0 green
    0xFFE03020,  // 1 red
    0xFFE0B000,  // 2 amber
    0xFF8030C0,  // 3 purple
    0xFF00A0B0,  // 4 teal
    0xFFE07000,  // 5 orange
    0xFFD040A0,  // 6 pink
    0xFF708000,  // 7 olive
};

// the colour of a token's centre: the type's palette entry when POSITIVE, else the same hue at
// 5/8 brightness
uint32_t tokenColour(int type, bool positive);
// the colour of a ray line by what it hit
uint32_t rayColour(HitKind kind);

// everything a snapshot draws besides the arena; spans may be empty.
struct SnapshotScene {
  // robots: index i in every span is robot i
  std::span<const float> robotX, robotY, robotHeadingDeg;
  std::span<const RobotStatus> robotStatus;  // empty: all Active
  std::span<const uint32_t> robotColour;     // 0xRRGGBB of active bodies; empty: all default
  float robotRadius = 16.0f;
  // tokens: index j in every span is token j
  std::span<const float> tokenX, tokenY;
  std::span<const int32_t> tokenType;
  std::span<const uint8_t> tokenAlive;  // empty: all alive; 0 = consumed, not drawn
  std::span<const int32_t> tokenCarrier;  // empty: none carried; >= 0: drawn on its robot
  float tokenRadius = 4.0f;
  // per type: nonzero when that type's current value is > 0
  std::span<const uint8_t> typePositive;
  // optional rays: the layout, and per robot raySpecs.size() readings (robot-major)
  std::span<const RaySpec> raySpecs;
  std::span<const RayHit> rayHits;
};

class SnapshotRenderer {
 public:
  // BACKGROUND_IMAGE may be empty (white); throws ConfigError when it cannot be loaded
  SnapshotRenderer(const Arena& arena, const std::filesystem::path& backgroundImage);
  ~SnapshotRenderer();
  SnapshotRenderer(const SnapshotRenderer&) = delete;
  SnapshotRenderer& operator=(const SnapshotRenderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // redraws the whole image: base, then the scene
  void render(const SnapshotScene& scene);
  // writes the image as PNG through a temporary file in the same folder and a rename; throws
  // std::runtime_error on failure
  void savePng(const std::filesystem::path& path) const;
  // the colour at (x, y) as 0xAARRGGBB; (x, y) must lie inside the image
  uint32_t pixel(int x, int y) const;

 private:
  struct SurfaceDeleter {
    void operator()(SDL_Surface* surface) const;
  };
  using SurfacePtr = std::unique_ptr<SDL_Surface, SurfaceDeleter>;

  void drawTokens(const SnapshotScene& scene);
  void drawRays(const SnapshotScene& scene);
  void drawRobots(const SnapshotScene& scene);
  void drawCarried(const SnapshotScene& scene);

  int width_ = 0, height_ = 0;
  SurfacePtr base_;   // background and walls, drawn once
  SurfacePtr image_;  // the current snapshot
};

}  // namespace swarmsim
