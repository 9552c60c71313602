// raster.h — a tiny software rasteriser on a 32-bit pixel buffer (no SDL).
//
// Pixel (i, j) covers [i, i+1) x [j, j+1) and is tested at its centre (i + 0.5, j + 0.5).
// Everything outside the buffer is clipped silently.
#pragma once

#include <cstdint>

namespace swarmsim {

struct PixelView {
  uint32_t* pixels = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;  // pixels per row

  void set(int x, int y, uint32_t colour) {
    if (x >= 0 && y >= 0 && x < width && y < height) pixels[y * stride + x] = colour;
  }
  uint32_t get(int x, int y) const { return pixels[y * stride + x]; }
};

// every pixel whose centre lies within RADIUS of (cx, cy), and always the pixel holding (cx, cy)
void fillDisc(PixelView view, float cx, float cy, float radius, uint32_t colour);
// every pixel whose centre lies at a distance in (radius - thickness, radius] from (cx, cy)
void drawRing(PixelView view, float cx, float cy, float radius, float thickness, uint32_t colour);
// a one-pixel line from (x0, y0) to (x1, y1), both ends included
void drawLine(PixelView view, float x0, float y0, float x1, float y1, uint32_t colour);

}  // namespace swarmsim
