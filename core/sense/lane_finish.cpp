// lane_finish.cpp — the end of the lane walks: each ray's walls up to its nearest disc, and
// its reading, sixteen rays at a time (AVX-512).
//
// The same single-precision operations per lane as RayCaster::finish and WallBoxes::cast, in
// the same order, so the same bits. What changes is the loop: the one-ray code tests a ray's
// four boxes in one vector, here one box is tested against sixteen rays. The gate runs for
// every ray, masked; the rays it does not clear (one in seven in a wander run) are listed and
// their boxes tested sixteen listed rays at a time, instead of the boxes for all sixteen rays
// of every vector holding one such ray (seven vectors in ten; sense 1.4-5% faster).
#include <limits>

#include "sense/lane_walk.h"
#include "simd/avx512_target.h"

namespace swarmsim {

#if defined(SWARMSIM_AVX512_KERNELS)

namespace {

// the slab [LO, HI) of one axis: where each lane's ray (origin O, direction's inverse PER, 1 / d;
// POINTS where d is positive, STILL where it is 0) is in it, [ENTER, LEAVE)
SWARMSIM_AVX512_INLINE void slab(__m512 lo, __m512 hi, __m512 o, __m512 per, __mmask16 points,
                                 __mmask16 still, __m512& enter, __m512& leave) {
  const __m512 inf = _mm512_set1_ps(std::numeric_limits<float>::infinity());
  const __m512 minusInf = _mm512_set1_ps(-std::numeric_limits<float>::infinity());
  const __m512 in = _mm512_mul_ps(_mm512_sub_ps(_mm512_mask_mov_ps(hi, points, lo), o), per);
  const __m512 out = _mm512_mul_ps(_mm512_sub_ps(_mm512_mask_mov_ps(lo, points, hi), o), per);
  const __mmask16 inside =
      _mm512_cmp_ps_mask(lo, o, _CMP_LE_OQ) & _mm512_cmp_ps_mask(o, hi, _CMP_LT_OQ);
  enter = _mm512_mask_mov_ps(in, still, _mm512_mask_mov_ps(inf, inside, minusInf));
  leave = _mm512_mask_mov_ps(out, still, inf);
}

// the nearest wall box along each lane's ray, +inf for none (WallBoxes::cast's slab test, one
// box against sixteen rays; the least entry over the boxes is the same in any order, since the
// entries are never NaN nor -0)
SWARMSIM_AVX512_INLINE __m512 nearestBox(const WallBoxes::Box* boxes, int count, __m512 x, __m512 y,
                                         __m512 ux, __m512 uy) {
  const __m512 zero = _mm512_setzero_ps();
  const __m512 inf = _mm512_set1_ps(std::numeric_limits<float>::infinity());
  const __mmask16 pointsX = _mm512_cmp_ps_mask(ux, zero, _CMP_GT_OQ);
  const __mmask16 pointsY = _mm512_cmp_ps_mask(uy, zero, _CMP_GT_OQ);
  const __mmask16 stillX = _mm512_cmp_ps_mask(ux, zero, _CMP_EQ_OQ);
  const __mmask16 stillY = _mm512_cmp_ps_mask(uy, zero, _CMP_EQ_OQ);
  // (the crossings as products with the direction's inverse, WallBoxes::crossing: two
  // divisions per ray, not four per box)
  const __m512 one = _mm512_set1_ps(1.0f);
  const __m512 perX = _mm512_div_ps(one, ux), perY = _mm512_div_ps(one, uy);
  __m512 least = inf;
  for (int b = 0; b < count; ++b) {
    const WallBoxes::Box& box = boxes[b];
    __m512 enterX, leaveX, enterY, leaveY;
    slab(_mm512_set1_ps(box.x0), _mm512_set1_ps(box.x1), x, perX, pointsX, stillX, enterX, leaveX);
    slab(_mm512_set1_ps(box.y0), _mm512_set1_ps(box.y1), y, perY, pointsY, stillY, enterY, leaveY);
    // in the box from the later entry (0 when the origin is in it) until the earlier exit
    const __m512 enter = _mm512_max_ps(_mm512_max_ps(enterX, enterY), zero);
    const __m512 leave = _mm512_min_ps(leaveX, leaveY);
    const __mmask16 hit = _mm512_cmp_ps_mask(enter, leave, _CMP_LT_OQ);
    least = _mm512_min_ps(least, _mm512_mask_mov_ps(inf, hit, enter));
  }
  return least;
}

// a mask of the points (x, y) in [0, width) x [0, height) (never a NaN)
SWARMSIM_AVX512_INLINE __mmask16 inImage(__m512 x, __m512 y, __m512 width, __m512 height) {
  const __m512 zero = _mm512_setzero_ps();
  return _mm512_cmp_ps_mask(x, zero, _CMP_GE_OQ) & _mm512_cmp_ps_mask(y, zero, _CMP_GE_OQ) &
         _mm512_cmp_ps_mask(x, width, _CMP_LT_OQ) & _mm512_cmp_ps_mask(y, height, _CMP_LT_OQ);
}

}  // namespace

SWARMSIM_AVX512 int laneFinish(const LaneWalls& walls, const float* ox, const float* oy,
                               const float* dx, const float* dy, const LaneHits& hits,
                               const LaneTokenTypes& types, int n, RayHit* out, int32_t* march) {
  // (a type worked out by compares where there are few: the gather's latency held up the
  // readings' shuffles)
  constexpr int kComparedTypes = 8;
  const bool compared = types.perType > 0 && types.types <= kComparedTypes;
  const __m512 zero = _mm512_setzero_ps(), half = _mm512_set1_ps(0.5f);
  const __m512 margin = _mm512_set1_ps(walls.margin), none = _mm512_set1_ps(-1.0f);
  const __m512 width = _mm512_set1_ps(walls.width), height = _mm512_set1_ps(walls.height);
  const __m512i blocksX = _mm512_set1_epi32(walls.blocksX);
  const __m128i blockShift = _mm_cvtsi32_si128(walls.blockShift);
  const __m512i nothingKey = _mm512_set1_epi32(kNothingKey), minusOne = _mm512_set1_epi32(-1);
  const __m512i indexMask = _mm512_set1_epi32(RayGrid::kIndexMask);
  const __m512i three = _mm512_set1_epi32(3), one = _mm512_set1_epi32(1);
  const __m512i tokenRank = _mm512_set1_epi32(kTokenRank);
  const __m512i lane = _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
  int marched = 0;
  for (int q = 0; q < n; q += 16) {
    const int left = n - q;
    const __mmask16 m =
        left >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << left) - 1u);
    const __m512 x = _mm512_maskz_loadu_ps(m, ox + q), y = _mm512_maskz_loadu_ps(m, oy + q);
    const __m512 ux = _mm512_maskz_loadu_ps(m, dx + q), uy = _mm512_maskz_loadu_ps(m, dy + q);
    __m512 t = _mm512_maskz_loadu_ps(m, hits.t + q);
    const __m512i key = _mm512_maskz_loadu_epi32(m, hits.key + q);
    // (sixteen flags in one load; byte by byte only for the last few rays)
    __m128i nearFlags;
    if (left >= 16) {
      nearFlags = _mm_loadu_si128(reinterpret_cast<const __m128i*>(hits.nearWall + q));
    } else {
      alignas(16) uint8_t nearBytes[16] = {};
      for (int k = 0; k < left; ++k) nearBytes[k] = hits.nearWall[k + q];
      nearFlags = _mm_load_si128(reinterpret_cast<const __m128i*>(nearBytes));
    }
    const __mmask16 near =
        _mm512_test_epi32_mask(_mm512_cvtepu8_epi32(nearFlags), _mm512_set1_epi32(0xFF));
    // the gate: walls only near a wall, and only where the block map does not clear the
    // segment (a disc around its midpoint; 0 outside the image)
    const __m512 h = _mm512_mul_ps(half, t);
    const __m512 mx = _mm512_add_ps(x, _mm512_mul_ps(h, ux));
    const __m512 my = _mm512_add_ps(y, _mm512_mul_ps(h, uy));
    const __mmask16 mapped = inImage(mx, my, width, height);
    const __m512i block = _mm512_add_epi32(
        _mm512_mullo_epi32(_mm512_sra_epi32(_mm512_cvttps_epi32(my), blockShift), blocksX),
        _mm512_sra_epi32(_mm512_cvttps_epi32(mx), blockShift));
    const __m512 clearance = _mm512_mask_i32gather_ps(zero, mapped, block, walls.blockClearance, 4);
    const __mmask16 clear = _mm512_cmp_ps_mask(clearance, _mm512_add_ps(h, margin), _CMP_GE_OQ);
    const __mmask16 wallsAhead = static_cast<__mmask16>(near & ~clear & m);
    // (listed: the boxes are tested below for the listed rays only, sixteen at a time, or
    // the caller marches them)
    _mm512_mask_compressstoreu_epi32(march + marched, wallsAhead,
                                     _mm512_add_epi32(lane, _mm512_set1_epi32(q)));
    marched += __builtin_popcount(wallsAhead);
    // the disc's reading (rank 3 and index -1 for nothing); the kind from the rank (robots
    // 1 -> 2, tokens 2 -> 3, nothing 3 -> 0)
    const __m512i rank = _mm512_srai_epi32(key, RayGrid::kRankShift);
    const __mmask16 nothing = _mm512_cmpeq_epi32_mask(key, nothingKey);
    const __m512i index =
        _mm512_mask_mov_epi32(_mm512_and_si512(key, indexMask), nothing, minusOne);
    const __m512i kind = _mm512_and_si512(_mm512_add_epi32(rank, one), three);
    const __mmask16 token = static_cast<__mmask16>(_mm512_cmpeq_epi32_mask(rank, tokenRank) & m);
    __m512i type;
    if (compared) {
      type = _mm512_setzero_si512();
      for (int k = 1; k < types.types; ++k) {
        const __mmask16 beyond =
            _mm512_mask_cmpge_epi32_mask(token, index, _mm512_set1_epi32(k * types.perType));
        type = _mm512_mask_add_epi32(type, beyond, type, one);
      }
      type = _mm512_mask_mov_epi32(minusOne, token, type);
    } else {
      type = _mm512_mask_i32gather_epi32(minusOne, token, index, types.type, 4);
    }
    // four readings per 128-bit block: distance, kind (its upper bytes 0), type, index
    const __m512i d = _mm512_castps_si512(t);
    const __m512i dk0 = _mm512_unpacklo_epi32(d, kind), dk1 = _mm512_unpackhi_epi32(d, kind);
    const __m512i ti0 = _mm512_unpacklo_epi32(type, index);
    const __m512i ti1 = _mm512_unpackhi_epi32(type, index);
    // (rays j, j + 4, j + 8, j + 12 per vector, then blocks regrouped into rays in order)
    const __m512i r0 = _mm512_unpacklo_epi64(dk0, ti0), r1 = _mm512_unpackhi_epi64(dk0, ti0);
    const __m512i r2 = _mm512_unpacklo_epi64(dk1, ti1), r3 = _mm512_unpackhi_epi64(dk1, ti1);
    const __m512i a = _mm512_shuffle_i32x4(r0, r1, _MM_SHUFFLE(1, 0, 1, 0));
    const __m512i b = _mm512_shuffle_i32x4(r2, r3, _MM_SHUFFLE(1, 0, 1, 0));
    const __m512i c = _mm512_shuffle_i32x4(r0, r1, _MM_SHUFFLE(3, 2, 3, 2));
    const __m512i e = _mm512_shuffle_i32x4(r2, r3, _MM_SHUFFLE(3, 2, 3, 2));
    const __m512i readings[4] = {
        _mm512_shuffle_i32x4(a, b, _MM_SHUFFLE(2, 0, 2, 0)),
        _mm512_shuffle_i32x4(a, b, _MM_SHUFFLE(3, 1, 3, 1)),
        _mm512_shuffle_i32x4(c, e, _MM_SHUFFLE(2, 0, 2, 0)),
        _mm512_shuffle_i32x4(c, e, _MM_SHUFFLE(3, 1, 3, 1)),
    };
    static_assert(sizeof(RayHit) == 16, "a reading is four 32-bit words");
    for (int k = 0; k < 4 && 4 * k < left; ++k) {
      const int rays = left - 4 * k;
      const __mmask16 words = rays >= 4 ? static_cast<__mmask16>(0xFFFF)
                                        : static_cast<__mmask16>((1u << (4 * rays)) - 1u);
      _mm512_mask_storeu_epi32(out + q + 4 * k, words, readings[k]);
    }
  }
  if (walls.boxes == nullptr) return marched;
  // the listed rays' nearest wall boxes up to their discs (0 from outside the image): a wall
  // nearer than the disc is the reading (kind 1, type and index -1)
  for (int first = 0; first < marched; first += 16) {
    const int left = marched - first;
    const __mmask16 m =
        left >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << left) - 1u);
    const __m512i ray = _mm512_maskz_loadu_epi32(m, march + first);
    const __m512 x = _mm512_mask_i32gather_ps(zero, m, ray, ox, 4);
    const __m512 y = _mm512_mask_i32gather_ps(zero, m, ray, oy, 4);
    const __m512 ux = _mm512_mask_i32gather_ps(zero, m, ray, dx, 4);
    const __m512 uy = _mm512_mask_i32gather_ps(zero, m, ray, dy, 4);
    const __m512 t = _mm512_mask_i32gather_ps(zero, m, ray, hits.t, 4);
    const __m512 least = nearestBox(walls.boxes, walls.boxCount, x, y, ux, uy);
    __m512 wallT = _mm512_mask_mov_ps(none, _mm512_cmp_ps_mask(least, t, _CMP_LE_OQ), least);
    wallT = _mm512_mask_mov_ps(zero, inImage(x, y, width, height), wallT);
    alignas(64) float wallAt[16];
    _mm512_store_ps(wallAt, wallT);
    unsigned wall = static_cast<unsigned>(m & _mm512_cmp_ps_mask(wallT, zero, _CMP_GE_OQ));
    while (wall != 0) {
      const int k = __builtin_ctz(wall);
      wall &= wall - 1;
      out[march[first + k]] = RayHit{wallAt[k], HitKind::Wall, -1, -1};
    }
  }
  return 0;
}

#endif

}  // namespace swarmsim
