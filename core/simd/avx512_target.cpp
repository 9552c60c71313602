// avx512_target.cpp — whether this processor runs the AVX-512 kernels (asked once).
#include "simd/avx512_target.h"

namespace swarmsim {

bool avx512Supported() {
#if defined(SWARMSIM_AVX512_KERNELS)
  static const bool supported = __builtin_cpu_supports("avx512f");
  return supported;
#else
  return false;
#endif
}

}  // namespace swarmsim
