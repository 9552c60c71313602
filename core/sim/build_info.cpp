// build_info.cpp — the kernels in use (gitCommit() is generated: cmake/WriteGitCommit.cmake).
#include "sim/build_info.h"

#include "sense/lane_walk.h"
#include "simd/simd.h"

namespace swarmsim {

const char* kernelsInUse() {
  return laneWalkSupported() ? "AVX-512" : simd::kBaseline;
}

}  // namespace swarmsim
