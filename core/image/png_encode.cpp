// png_encode.cpp — PNG encoding with SDL2_image, into memory (the caller writes the file
// atomically).
#include <SDL.h>
#include <SDL_image.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "image/png_file.h"

namespace swarmsim {

namespace {

// an SDL_RWops that appends what is written to a string (IMG_SavePNG_RW only writes forward)
Sint64 sizeOfOut(SDL_RWops* ops) {
  return static_cast<Sint64>(static_cast<std::string*>(ops->hidden.unknown.data1)->size());
}

Sint64 seekInOut(SDL_RWops* ops, Sint64 offset, int whence) {
  // (only asking where the end is: the encoder never moves back)
  const Sint64 end = sizeOfOut(ops);
  return (whence == RW_SEEK_CUR || whence == RW_SEEK_END) && offset == 0 ? end : -1;
}

size_t readNothing(SDL_RWops*, void*, size_t, size_t) {
  return 0;
}

size_t appendToOut(SDL_RWops* ops, const void* data, size_t size, size_t count) {
  static_cast<std::string*>(ops->hidden.unknown.data1)
      ->append(static_cast<const char*>(data), size * count);
  return count;
}

int closeOut(SDL_RWops* ops) {
  SDL_FreeRW(ops);
  return 0;
}

struct SurfaceDeleter {
  void operator()(SDL_Surface* surface) const { SDL_FreeSurface(surface); }
};

}  // namespace

std::string encodePng(const uint32_t* argb, int width, int height, int pitch) {
  // the pixels as an SDL surface (no copy), then IMG_SavePNG_RW into OUT
  std::unique_ptr<SDL_Surface, SurfaceDeleter> surface(SDL_CreateRGBSurfaceWithFormatFrom(
      const_cast<uint32_t*>(argb), width, height, 32, pitch * 4, SDL_PIXELFORMAT_ARGB8888));
  if (!surface) throw std::runtime_error(std::string("cannot encode PNG: ") + SDL_GetError());
  std::string out;
  SDL_RWops* ops = SDL_AllocRW();
  if (!ops) throw std::runtime_error(std::string("cannot encode PNG: ") + SDL_GetError());
  ops->size = sizeOfOut;
  ops->seek = seekInOut;
  ops->read = readNothing;
  ops->write = appendToOut;
  ops->close = closeOut;
  ops->type = SDL_RWOPS_UNKNOWN;
  ops->hidden.unknown.data1 = &out;
  // (freedst = 1: the ops are closed, and freed, whatever happens)
  if (IMG_SavePNG_RW(surface.get(), ops, 1) != 0) {
    throw std::runtime_error(std::string("cannot encode PNG: ") + IMG_GetError());
  }
  return out;
}

}  // namespace swarmsim
