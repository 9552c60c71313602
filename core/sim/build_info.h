// build_info.h — what this build is: its commit and the ray kernels this processor runs.
#pragma once

namespace swarmsim {

// the commit the engine was built from (12 hex digits, "-dirty" when the checkout had
// changes, "unknown" outside git); written at every build, so never stale
const char* gitCommit();
// the kernels the ray casting and the robot queries run here: "AVX-512" (sixteen lanes) or
// "SSE2" (one ray at a time; the same results to the bit)
const char* kernelsInUse();

}  // namespace swarmsim
