// png_file.h — reading PNG images with libpng and writing them with SDL2_image, in memory
// (internal).
//
// libpng's own error and warning output is never printed: the reason is caught and becomes
// part of one message. Files are read whole by input_file (regular files only, with a size
// limit) and their 8-byte PNG signature checked before anything is decoded; a BMP, JPEG or GIF
// renamed .png is refused, never decoded.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace swarmsim {

// a decoded image: 8-bit R, G, B, A per pixel, rows top to bottom, no padding
struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4 bytes
};

// reads FILE, which must be a PNG of WIDTH x HEIGHT px. Throws ConfigError "FILE: <reason>" for
// a missing file, something not a regular file, not a PNG, a corrupt or truncated PNG or the
// wrong size (checked from the header, before the pixels are allocated); std::bad_alloc when
// memory runs out (an internal error, not bad input). SIZE_NOTE follows the expected size.
RgbaImage readPng(const std::filesystem::path& file, int width, int height,
                  const std::string& sizeNote);

// readPng's reading, but each row of 8-bit RGBA (WIDTH * 4 bytes) handed to ROW(CONTEXT, rgba,
// y), top to bottom, as it is decoded, without the whole image in memory (but for an
// interlaced PNG, which is decoded whole first); ROW must not throw. The same errors, some
// perhaps after the first rows were handed over
void readPngRows(const std::filesystem::path& file, int width, int height,
                 const std::string& sizeNote, void (*row)(void* context, const uint8_t* rgba, int y),
                 void* context);

// the same for a PNG of any size up to 16384 px a side (a background, scaled when drawn)
RgbaImage readPngAnySize(const std::filesystem::path& file);

// a PNG file's bytes for ARGB8888 pixels, PITCH pixels per row, encoded in memory by SDL2_image
// (png_encode.cpp); throws std::runtime_error if it fails (out of memory)
std::string encodePng(const uint32_t* argb, int width, int height, int pitch);

}  // namespace swarmsim
