// ray_reference.cpp — the exact, slow ray caster the fast one is tested against.
#include <cmath>
#include <limits>

#include "sense/ray_caster.h"

#include "sense/nearest_hit.h"

namespace swarmsim {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// the entry distance of the first wall pixel square along the ray within RANGE (Amanatides &
// Woo 1987, in double), or kNever
double wallDistance(const Arena& arena, double ox, double oy, double dx, double dy, double range) {
  int ix = static_cast<int>(std::floor(ox)), iy = static_cast<int>(std::floor(oy));
  if (arena.wall(ix, iy)) return 0;
  // per axis: the step, the distance to the next pixel boundary and between boundaries
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  double nextX = dx == 0 ? kNever : ((dx > 0 ? ix + 1 : ix) - ox) / dx;
  double nextY = dy == 0 ? kNever : ((dy > 0 ? iy + 1 : iy) - oy) / dy;
  const double deltaX = dx == 0 ? kNever : 1 / std::abs(dx);
  const double deltaY = dy == 0 ? kNever : 1 / std::abs(dy);
  // enter pixels in order until a wall or the end of the range
  for (;;) {
    double t = 0;
    if (nextX <= nextY) {
      t = nextX;
      ix += sx;
      nextX += deltaX;
    } else {
      t = nextY;
      iy += sy;
      nextY += deltaY;
    }
    if (t > range) return kNever;
    if (arena.wall(ix, iy)) return t;
  }
}

// the distance along the ray to the disc (centre cx, cy, radius r), 0 when it holds the origin,
// or kNever when the ray misses it
double discDistance(double ox, double oy, double dx, double dy, double cx, double cy, double r) {
  const double fx = cx - ox, fy = cy - oy;
  const double along = fx * dx + fy * dy;
  const double outside = fx * fx + fy * fy - r * r;  // > 0 when the origin is outside
  if (outside <= 0) return 0;
  if (along <= 0) return kNever;
  const double across = fx * dy - fy * dx;
  const double disc = r * r - across * across;
  if (disc < 0) return kNever;
  return outside / (along + std::sqrt(disc));  // = along - sqrt(disc), without cancellation
}

using Nearest = NearestHit<double>;

}  // namespace

RayHit castReference(const Arena& arena, const RayScene& scene, float ox, float oy, float dx,
                     float dy, float range, int ignoreRobot) {
  Nearest best{range};
  // walls
  const double wallT = wallDistance(arena, ox, oy, dx, dy, range);
  if (wallT <= range) best.offer(wallT, 0, -1);
  // every robot but the ignored one
  for (int i = 0; i < scene.robotCount; ++i) {
    if (i == ignoreRobot) continue;
    const double t =
        discDistance(ox, oy, dx, dy, scene.robotX[i], scene.robotY[i], scene.robotRadius);
    if (t <= range) best.offer(t, 1, i);
  }
  // every live token
  for (int i = 0; i < scene.tokenCount; ++i) {
    if (scene.tokenAlive != nullptr && !scene.tokenAlive[i]) continue;
    const double t =
        discDistance(ox, oy, dx, dy, scene.tokenX[i], scene.tokenY[i], scene.tokenRadius);
    if (t <= range) best.offer(t, 2, i);
  }
  // the reading
  RayHit hit;
  hit.distance = static_cast<float>(best.t);
  switch (best.rank) {
    case 0:
      hit.kind = HitKind::Wall;
      break;
    case 1:
      hit.kind = HitKind::Robot;
      hit.index = best.index;
      break;
    case 2:
      hit.kind = HitKind::Token;
      hit.index = best.index;
      hit.type = scene.tokenType[best.index];
      break;
    default:
      hit.distance = range;
      break;
  }
  return hit;
}

}  // namespace swarmsim
