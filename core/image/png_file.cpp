// png_file.cpp — PNG decoding with libpng, its messages caught.
#include "image/png_file.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <new>
#include <stdexcept>
#include <utility>
#include <vector>

#include "config/input_file.h"
#include "swarmsim/config.h"

namespace swarmsim {

namespace {

// a PNG image is a few MiB at most; anything larger is not an arena
constexpr size_t kMaxPngBytes = size_t{256} << 20;
// the largest side of an image read at any size
constexpr png_uint_32 kMaxSide = 16384;
constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

// what libpng said, kept instead of printed; the error handler returns by longjmp
struct PngContext {
  std::jmp_buf jump;
  char error[200] = {};
  bool outOfMemory = false;
  // reading: the bytes and how far they are read
  const unsigned char* data = nullptr;
  size_t size = 0;
  size_t at = 0;
};

PngContext& contextOf(png_structp png) {
  return *static_cast<PngContext*>(png_get_error_ptr(png));
}

extern "C" void onPngError(png_structp png, png_const_charp message) {
  PngContext& context = contextOf(png);
  std::strncpy(context.error, message ? message : "unknown error", sizeof context.error - 1);
  context.outOfMemory = message && std::strstr(message, "memory") != nullptr;
  std::longjmp(context.jump, 1);
}

// warnings (a bad CRC in an ancillary chunk, an unknown profile) do not stop the decoding
extern "C" void onPngWarning(png_structp, png_const_charp) {}

extern "C" void readFromMemory(png_structp png, png_bytep into, png_size_t length) {
  auto& context = *static_cast<PngContext*>(png_get_io_ptr(png));
  if (length > context.size - context.at) png_error(png, "the file is truncated");
  std::memcpy(into, context.data + context.at, length);
  context.at += length;
}

// what a file that is not a PNG looks like, from its first bytes
std::string notPngReason(const std::string& bytes) {
  const auto starts = [&](std::string_view head) { return bytes.rfind(head, 0) == 0; };
  std::string what = "not a PNG file (no PNG signature";
  if (starts("BM")) return what + "; it looks like a BMP image)";
  if (starts("\xFF\xD8\xFF")) return what + "; it looks like a JPEG image)";
  if (starts("GIF8")) return what + "; it looks like a GIF image)";
  if (starts("II*") || starts("MM\x00*")) return what + "; it looks like a TIFF image)";
  if (starts("RIFF")) return what + "; it looks like a WebP or RIFF file)";
  if (bytes.empty()) return "the file is empty, not a PNG file";
  return what + ")";
}

// where the decoded pixels go: ALLOCATE(TARGET, BYTES) gives a buffer (nullptr: out of
// memory); without ROW it is the whole image's, with ROW one row's, handed to ROW(TARGET,
// pixels, y) row by row, top to bottom (an interlaced image is decoded whole first, into a
// buffer of its own size, then handed over row by row). Neither may throw
struct PixelSink {
  unsigned char* (*allocate)(void* target, size_t bytes);
  void (*row)(void* target, const unsigned char* pixels, int y);
  void* target;
};

// the decoding, apart from everything with a destructor (longjmp skips destructors). Returns
// 0 on success, 1 on a libpng error (CONTEXT.error), 2 on a size other than WIDTH x HEIGHT
// (SEEN_WIDTH and SEEN_HEIGHT hold the size; a WIDTH of 0 takes any size up to kMaxSide).
// The pixels go to SINK, allocated once the size is known to be right.
int decode(PngContext& context, int width, int height, png_uint_32& seenWidth,
           png_uint_32& seenHeight, const PixelSink& sink) {
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &context, onPngError, onPngWarning);
  if (!png) throw std::bad_alloc();
  png_infop info = png_create_info_struct(png);
  // (volatile: it is set after setjmp and read after the longjmp)
  png_bytep* volatile rows = nullptr;
  if (setjmp(context.jump)) {
    png_free(png, rows);
    png_destroy_read_struct(&png, &info, nullptr);
    return 1;
  }
  if (!info) png_error(png, "out of memory");
  png_set_read_fn(png, &context, readFromMemory);
  png_read_info(png, info);
  seenWidth = png_get_image_width(png, info);
  seenHeight = png_get_image_height(png, info);
  const bool anySize = width == 0 && seenWidth <= kMaxSide && seenHeight <= kMaxSide;
  if (!anySize && (seenWidth != static_cast<png_uint_32>(width) ||
                   seenHeight != static_cast<png_uint_32>(height))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return 2;
  }
  // every kind of PNG to 8-bit RGBA, as SDL2_image reads them: palette and gray expanded,
  // 16-bit channels cut to their high byte, tRNS as alpha, opaque alpha added
  const png_byte colourType = png_get_color_type(png, info);
  if (png_get_bit_depth(png, info) == 16) png_set_strip_16(png);
  if (colourType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colourType == PNG_COLOR_TYPE_GRAY || colourType == PNG_COLOR_TYPE_GRAY_ALPHA) {
    png_set_expand_gray_1_2_4_to_8(png);
    png_set_gray_to_rgb(png);
  }
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  // (the size from here on is the file's, known to be the one wanted)
  const size_t stride = static_cast<size_t>(seenWidth) * 4;
  if (png_get_rowbytes(png, info) != stride) png_error(png, "unexpected row layout");
  if (sink.row != nullptr && png_get_interlace_type(png, info) == PNG_INTERLACE_NONE) {
    // row by row through one row's buffer
    unsigned char* pixels = sink.allocate(sink.target, stride);
    if (!pixels) png_error(png, "out of memory");
    for (png_uint_32 y = 0; y < seenHeight; ++y) {
      png_read_row(png, pixels, nullptr);
      sink.row(sink.target, pixels, static_cast<int>(y));
    }
  } else {
    unsigned char* pixels = sink.allocate(sink.target, stride * seenHeight);
    if (!pixels) png_error(png, "out of memory");
    rows = static_cast<png_bytep*>(png_malloc(png, sizeof(png_bytep) * seenHeight));
    for (png_uint_32 y = 0; y < seenHeight; ++y) rows[y] = pixels + stride * y;
    png_read_image(png, rows);
    if (sink.row != nullptr) {
      for (png_uint_32 y = 0; y < seenHeight; ++y) {
        sink.row(sink.target, rows[y], static_cast<int>(y));
      }
    }
  }
  png_read_end(png, nullptr);
  png_free(png, rows);
  png_destroy_read_struct(&png, &info, nullptr);
  return 0;
}

// the pixel buffer of an RgbaImage; nullptr when memory runs out
unsigned char* allocatePixels(void* target, size_t bytes) {
  try {
    auto& image = *static_cast<RgbaImage*>(target);
    image.rgba.resize(bytes);
    return image.rgba.data();
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}

// a rows reader's buffer and the caller's row function
struct RowTarget {
  std::vector<unsigned char> buffer;
  void (*row)(void* context, const uint8_t* rgba, int y);
  void* context;
};

unsigned char* allocateRows(void* target, size_t bytes) {
  try {
    auto& rows = *static_cast<RowTarget*>(target);
    rows.buffer.resize(bytes);
    return rows.buffer.data();
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}

void handRow(void* target, const unsigned char* pixels, int y) {
  auto& rows = *static_cast<RowTarget*>(target);
  rows.row(rows.context, pixels, y);
}

// reads FILE and decodes it into SINK (readPng's checks and messages); returns its size
std::pair<int, int> readInto(const std::filesystem::path& file, int width, int height,
                             const std::string& sizeNote, const PixelSink& sink) {
  const std::string name = escapeText(file.string());
  const std::string expected =
      width == 0 ? "at most " + std::to_string(kMaxSide) + "x" + std::to_string(kMaxSide)
                 : std::to_string(width) + "x" + std::to_string(height) + sizeNote;
  // a regular file, whole, that starts with the PNG signature
  std::string reason;
  const std::optional<std::string> bytes = input_file::read(file, kMaxPngBytes, reason);
  if (!bytes) {
    throw ConfigError(name + ": " + reason + ", expected a PNG image of " + expected + " px");
  }
  if (bytes->size() < sizeof kPngSignature ||
      std::memcmp(bytes->data(), kPngSignature, sizeof kPngSignature) != 0) {
    throw ConfigError(name + ": cannot read image: " + notPngReason(*bytes) +
                      ", expected a PNG image of " + expected + " px");
  }
  PngContext context;
  context.data = reinterpret_cast<const unsigned char*>(bytes->data());
  context.size = bytes->size();
  png_uint_32 seenWidth = 0, seenHeight = 0;
  const int result = decode(context, width, height, seenWidth, seenHeight, sink);
  if (result == 1) {
    if (context.outOfMemory) throw std::bad_alloc();
    throw ConfigError(name + ": cannot read image: corrupt PNG (" + escapeText(context.error) +
                      "), expected a PNG image of " + expected + " px");
  }
  if (result == 2) {
    throw ConfigError(name + ": image is " + std::to_string(seenWidth) + "x" +
                      std::to_string(seenHeight) + " px, expected " + expected);
  }
  return {static_cast<int>(seenWidth), static_cast<int>(seenHeight)};
}

}  // namespace

RgbaImage readPng(const std::filesystem::path& file, int width, int height,
                  const std::string& sizeNote) {
  RgbaImage image;
  const auto [w, h] = readInto(file, width, height, sizeNote, {allocatePixels, nullptr, &image});
  image.width = w;
  image.height = h;
  return image;
}

void readPngRows(const std::filesystem::path& file, int width, int height,
                 const std::string& sizeNote, void (*row)(void*, const uint8_t*, int),
                 void* context) {
  RowTarget target{{}, row, context};
  readInto(file, width, height, sizeNote, {allocateRows, handRow, &target});
}

RgbaImage readPngAnySize(const std::filesystem::path& file) {
  return readPng(file, 0, 0, "");
}

}  // namespace swarmsim
