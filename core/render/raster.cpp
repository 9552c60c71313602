#include "render/raster.h"

#include <algorithm>
#include <cmath>

namespace swarmsim {

namespace {

// calls f(i, j, squaredDistance) for every pixel of the disc's bounding box inside the view
template <class F>
void forEachPixelNear(PixelView view, float cx, float cy, float radius, F&& f) {
  if (!std::isfinite(cx) || !std::isfinite(cy) || !(radius >= 0)) return;
  const int x0 = std::max(0, static_cast<int>(std::floor(cx - radius)));
  const int y0 = std::max(0, static_cast<int>(std::floor(cy - radius)));
  const int x1 = std::min(view.width - 1, static_cast<int>(std::floor(cx + radius)));
  const int y1 = std::min(view.height - 1, static_cast<int>(std::floor(cy + radius)));
  for (int j = y0; j <= y1; ++j) {
    const float dy = static_cast<float>(j) + 0.5f - cy;
    for (int i = x0; i <= x1; ++i) {
      const float dx = static_cast<float>(i) + 0.5f - cx;
      f(i, j, dx * dx + dy * dy);
    }
  }
}

}  // namespace

void fillDisc(PixelView view, float cx, float cy, float radius, uint32_t colour) {
  const float r2 = radius * radius;
  forEachPixelNear(view, cx, cy, radius, [&](int i, int j, float d2) {
    if (d2 <= r2) view.set(i, j, colour);
  });
  // the centre pixel, even for a disc smaller than a pixel
  if (std::isfinite(cx) && std::isfinite(cy))
    view.set(static_cast<int>(std::floor(cx)), static_cast<int>(std::floor(cy)), colour);
}

void drawRing(PixelView view, float cx, float cy, float radius, float thickness, uint32_t colour) {
  const float outer2 = radius * radius;
  const float innerRadius = std::max(0.0f, radius - thickness);
  const float inner2 = innerRadius * innerRadius;
  forEachPixelNear(view, cx, cy, radius, [&](int i, int j, float d2) {
    if (d2 <= outer2 && d2 > inner2) view.set(i, j, colour);
  });
}

void drawLine(PixelView view, float x0, float y0, float x1, float y1, uint32_t colour) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  // clip the segment to the view rectangle (Liang-Barsky), so stepping costs at most its size;
  // an end cut by an edge is put exactly on that edge (no cancellation on huge segments)
  const double dx = static_cast<double>(x1) - x0, dy = static_cast<double>(y1) - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {static_cast<double>(x0), view.width - static_cast<double>(x0),
                       static_cast<double>(y0), view.height - static_cast<double>(y0)};
  const double edge[4] = {0.0, static_cast<double>(view.width), 0.0,
                          static_cast<double>(view.height)};
  double enter = 0.0, leave = 1.0;
  int enterSide = -1, leaveSide = -1;
  for (int side = 0; side < 4; ++side) {
    if (p[side] == 0.0) {
      if (q[side] < 0.0) return;  // parallel to this edge and outside it
      continue;
    }
    const double t = q[side] / p[side];
    if (p[side] < 0.0 && t > enter) {
      enter = t;
      enterSide = side;
    } else if (p[side] > 0.0 && t < leave) {
      leave = t;
      leaveSide = side;
    }
  }
  if (enter > leave) return;
  double ax = x0 + enter * dx, ay = y0 + enter * dy;
  double bx = x0 + leave * dx, by = y0 + leave * dy;
  if (enterSide >= 0) (enterSide < 2 ? ax : ay) = edge[enterSide];
  if (leaveSide >= 0) (leaveSide < 2 ? bx : by) = edge[leaveSide];

  // sample once per pixel along the longer axis of the clipped part
  const double spanX = bx - ax, spanY = by - ay;
  const int steps =
      std::max(1, static_cast<int>(std::ceil(std::max(std::abs(spanX), std::abs(spanY)))));
  for (int k = 0; k <= steps; ++k) {
    view.set(static_cast<int>(std::floor(ax + k * spanX / steps)),
             static_cast<int>(std::floor(ay + k * spanY / steps)), colour);
  }
}

}  // namespace swarmsim
