// line_aligned.h — an allocator whose blocks start on a 64-byte cache line, for the per-robot
// arrays the hot loops read a line at a time (a network's weight columns: sixteen floats, one
// AVX-512 vector, each exactly one line). Where the heap puts a plain vector's block, and so
// how its sixteen-float columns straddle lines, depended on everything allocated before it
// (the build folder's path, the environment's size), which moved whole runs by 3-8%.
#pragma once

#include <cstddef>
#include <new>

namespace swarmsim::medea {

inline constexpr size_t kCacheLine = 64;

template <class T>
struct LineAligned {
  using value_type = T;
  LineAligned() = default;
  template <class U>
  LineAligned(const LineAligned<U>&) {}
  T* allocate(size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{kCacheLine}));
  }
  // (the unsized aligned delete: clang declares the sized one only with -fsized-deallocation)
  void deallocate(T* p, size_t /*n*/) { ::operator delete(p, std::align_val_t{kCacheLine}); }
  template <class U>
  bool operator==(const LineAligned<U>&) const {
    return true;
  }
};

// floats from whole lines: N rounded up to a multiple of sixteen
inline constexpr size_t wholeLines(size_t n) { return (n + 15) / 16 * 16; }

}  // namespace swarmsim::medea
