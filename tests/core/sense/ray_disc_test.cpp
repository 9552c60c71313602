// ray_disc_test.cpp — the casters' ray-disc test, worked by hand, and its four-lane form equal
// to the one-lane form to the bit.
#include "sense/ray_disc.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

// the ray from the origin along +x, up to 7, against a disc of radius 2 at (FX, FY)
RayDiscHit<float> alongX(float fx, float fy) {
  return rayDisc(fx, fy, 2.0f, 1.0f, 0.0f, 7.0f, 0.0f);
}

TEST(RayDisc, WorkedCases) {
  // centred on the ray 5 ahead: entered at 5 - 2
  RayDiscHit<float> at = alongX(5, 0);
  EXPECT_TRUE(at.hit);
  EXPECT_EQ(at.entry(0.0f), 3.0f);
  // 1 off the ray: the half-chord is sqrt(4 - 1), entered at 5 - sqrt(3)
  at = alongX(5, 1);
  EXPECT_TRUE(at.hit);
  EXPECT_EQ(at.entry(0.0f), 5.0f - std::sqrt(3.0f));
  // the origin inside (centre 1 ahead, or 1 behind): 0
  EXPECT_TRUE(alongX(1, 0).hit);
  EXPECT_EQ(alongX(1, 0).entry(0.0f), 0.0f);
  EXPECT_EQ(alongX(-1, 0).entry(0.0f), 0.0f);
  // wholly behind, beside the ray (3 off, radius 2), entered beyond the limit (10 - 2 > 7):
  // missed; entered just within it (9 - 2 = 7): hit
  EXPECT_FALSE(alongX(-5, 0).hit);
  EXPECT_FALSE(alongX(5, 3).hit);
  EXPECT_FALSE(alongX(10, 0).hit);
  EXPECT_TRUE(alongX(9, 0).hit);
  EXPECT_EQ(alongX(9, 0).entry(0.0f), 7.0f);
  // a NaN centre (an empty lane) is missed
  EXPECT_FALSE(alongX(std::numeric_limits<float>::quiet_NaN(), 0).hit);
}

TEST(RayDisc, FourLanesAreOneLaneToTheBit) {
  Rng rng(5);
  for (int k = 0; k < 2000; ++k) {
    alignas(16) float fx[4], fy[4], r[4];
    for (int j = 0; j < 4; ++j) {
      fx[j] = static_cast<float>(rng.uniform(-40, 40));
      fy[j] = static_cast<float>(rng.uniform(-20, 20));
      r[j] = static_cast<float>(rng.uniform(1, 16));
    }
    const double a = rng.uniform(0, 6.283185307179586);
    const float dx = static_cast<float>(std::cos(a)), dy = static_cast<float>(std::sin(a));
    const float limit = static_cast<float>(rng.uniform(0, 50));
    const simd::Float4 zero = simd::zero4();
    const RayDiscHit<simd::Float4> lanes =
        rayDisc(simd::loadAligned(fx), simd::loadAligned(fy), simd::loadAligned(r), simd::splat(dx),
                simd::splat(dy), simd::splat(limit), zero);
    alignas(16) float t[4];
    simd::storeAligned(t, lanes.entry(zero));
    for (int j = 0; j < 4; ++j) {
      const RayDiscHit<float> one = rayDisc(fx[j], fy[j], r[j], dx, dy, limit, 0.0f);
      ASSERT_EQ((simd::bits(lanes.hit) >> j) & 1u, one.hit ? 1u : 0u) << k << " lane " << j;
      if (one.hit) {
        ASSERT_EQ(std::bit_cast<uint32_t>(t[j]), std::bit_cast<uint32_t>(one.entry(0.0f)))
            << k << " lane " << j;
      }
    }
  }
}

}  // namespace
}  // namespace swarmsim
