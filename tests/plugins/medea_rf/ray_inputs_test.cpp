// ray_inputs_test.cpp — the network's inputs: worked by hand, and eight at once == ray by ray.
#include "ray_inputs.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "swarmsim/rng.h"

namespace swarmsim::medea {
namespace {

// eight readings worked by hand, range 196: proximity d / 196 (1 for nothing or beyond), the
// multiplier of a token's type (types 0 and 1: 0.5 and -0.25), else 0
TEST(RayInputs, HandWorked) {
  const std::vector<RayHit> hits = {{49, HitKind::Token, 0, 7},      {98, HitKind::Token, 1, 2},
                                    {196, HitKind::Nothing, -1, -1}, {0, HitKind::Wall, -1, -1},
                                    {147, HitKind::Robot, -1, 5},    {250, HitKind::Wall, -1, -1},
                                    {196, HitKind::Robot, -1, 3},    {19.6f, HitKind::Token, 1, 9}};
  const double multiplier[2] = {0.5, -0.25};
  const float perRange = 1.0f / 196.0f;
  const float expected[16] = {0.25f, 0.5f, 0.5f, -0.25f, 1.0f, 0.0f, 0.0f, 0.0f,
                              0.75f, 0.0f, 1.0f, 0.0f,   1.0f, 0.0f, 0.1f, -0.25f};
  float rayByRay[16], eightAtOnce[16];
  rayInputs(hits.data(), 8, multiplier, perRange, rayByRay);
  eightRayInputs(hits.data(), multiplier, 2, perRange, eightAtOnce);
  for (int i = 0; i < 16; ++i) {
    EXPECT_NEAR(rayByRay[i], expected[i], 1e-7) << "input " << i;
    EXPECT_EQ(eightAtOnce[i], rayByRay[i]) << "input " << i;
  }
}

// random readings of every kind, distances up to beyond the range (and exactly at it), one to
// four token types, garbage in the kind's padding bytes: the same bits both ways
TEST(RayInputs, EightAtOnceGiveTheRayByRayBits) {
  Rng rng(77);
  for (int round = 0; round < 20000; ++round) {
    const int types = 1 + static_cast<int>(rng.below(4));
    double multiplier[4];
    for (double& m : multiplier) m = rng.uniform(-1.0, 1.0);
    const float range = static_cast<float>(rng.uniform(50.0, 400.0));
    std::vector<RayHit> hits(8);
    std::memset(static_cast<void*>(hits.data()), 0xA5, hits.size() * sizeof(RayHit));
    for (RayHit& hit : hits) {
      hit.kind = static_cast<HitKind>(rng.below(4));
      const uint64_t where = rng.below(10);
      hit.distance = where == 0   ? range
                     : where == 1 ? 0.0f
                                  : static_cast<float>(rng.uniform(0.0, 1.3 * range));
      hit.type = hit.kind == HitKind::Token ? static_cast<int32_t>(rng.below(types)) : -1;
      hit.index = static_cast<int32_t>(rng.below(100));
    }
    float rayByRay[16], eightAtOnce[16];
    rayInputs(hits.data(), 8, multiplier, 1.0f / range, rayByRay);
    eightRayInputs(hits.data(), multiplier, types, 1.0f / range, eightAtOnce);
    ASSERT_EQ(std::memcmp(rayByRay, eightAtOnce, sizeof rayByRay), 0) << "round " << round;
  }
}

}  // namespace
}  // namespace swarmsim::medea
