// lane_walk.cpp — four ray walks in flight, their disc tests in one AVX-512 vector.
#include "sense/lane_walk.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SWARMSIM_LANE_WALK 1
#include <immintrin.h>
// (GCC 12's AVX-512 intrinsics start from _mm512_undefined_*(), which its uninitialised-use
// warnings flag at every call)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#endif

namespace swarmsim {

#if defined(SWARMSIM_LANE_WALK)

// (every function here is compiled for AVX-512F alone and called only after the processor
// said it has it; nothing here is inline code shared with the rest of the program)
#define SWARMSIM_AVX512 __attribute__((target("avx512f")))
#define SWARMSIM_AVX512_INLINE __attribute__((target("avx512f"), always_inline)) inline

namespace {

constexpr int kRays = 4;
constexpr int kFlights = 4;  // rays in flight: ray b owns the 128-bit block b of a 16-lane vector

// the lanes a refill hands out: for a 4-bit mask of free lanes, the position of each free
// lane among them (lane b takes the stream's next ray + this)
struct ExpandTable {
  int32_t at[16][kRays];
  constexpr ExpandTable() : at{} {
    for (int mask = 0; mask < 16; ++mask) {
      int taken = 0;
      for (int b = 0; b < kRays; ++b) {
        at[mask][b] = taken;
        if ((mask >> b) & 1) ++taken;
      }
    }
  }
};
constexpr ExpandTable kExpand;

// a 4-bit mask of rays as the 16-bit mask of their blocks
SWARMSIM_AVX512 inline __mmask16 blocksOf(unsigned rays) {
  return static_cast<__mmask16>(((rays & 1u) ? 0x000Fu : 0u) | ((rays & 2u) ? 0x00F0u : 0u) |
                                ((rays & 4u) ? 0x0F00u : 0u) | ((rays & 8u) ? 0xF000u : 0u));
}

// a 4-bit mask of rays as all-ones lanes of a 4-lane vector
SWARMSIM_AVX512 inline __m128i lanesOf(unsigned rays) {
  const __m128i bit = _mm_setr_epi32(1, 2, 4, 8);
  return _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(static_cast<int>(rays)), bit), bit);
}

// the four rays' values from the stream at NEXT, lane b taking entry NEXT + at[b], into the
// lanes of TAKE; the others keep OLD
SWARMSIM_AVX512 inline __m128 takeFloats(__m128 old, const float* stream, int next, __m128i at,
                                         __m128i take) {
  const __m128 fresh = _mm_permutevar_ps(_mm_loadu_ps(stream + next), at);
  return _mm_blendv_ps(old, fresh, _mm_castsi128_ps(take));
}
SWARMSIM_AVX512 inline __m128i takeInts(__m128i old, const int32_t* stream, int next, __m128i at,
                                        __m128i take) {
  const __m128 fresh =
      _mm_permutevar_ps(_mm_loadu_ps(reinterpret_cast<const float*>(stream + next)), at);
  return _mm_castps_si128(_mm_blendv_ps(_mm_castsi128_ps(old), fresh, _mm_castsi128_ps(take)));
}

// the same for values spread over blocks: block b takes entry NEXT + at[b] (AT16 holding at[b]
// in block b) where BLOCKS says, the others keep OLD
SWARMSIM_AVX512 inline __m512 takeSpread(__m512 old, const float* stream, int next, __m512i at16,
                                         __mmask16 blocks) {
  return _mm512_mask_permutexvar_ps(old, blocks, at16,
                                    _mm512_castps128_ps512(_mm_loadu_ps(stream + next)));
}

// each ray's value in all four lanes of its block
SWARMSIM_AVX512 inline __m512 spread(__m128 v) {
  const __m512i rep = _mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3);
  return _mm512_permutexvar_ps(rep, _mm512_castps128_ps512(v));
}
// a nearest hit as one 64-bit number: the distance's bits above the key. Distances are >= 0,
// whose bits order as the floats do, so the smallest number is the nearest hit, ties to the
// lowest key (walls 0 < robots 1 < tokens 2 < nothing 3, then the index: NearestHit's rule)
inline int64_t nearestOf(float distance) {
  return static_cast<int64_t>(
      (static_cast<uint64_t>(__builtin_bit_cast(uint32_t, distance)) << 32) |
      static_cast<uint32_t>(kNothingKey));
}
// each ray's nearest distance and key, from its block's numbers
SWARMSIM_AVX512 inline __m128 nearestDistances(__m512i nearest) {
  const __m512i pick = _mm512_setr_epi32(1, 5, 9, 13, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  return _mm512_castps512_ps128(_mm512_permutexvar_ps(pick, _mm512_castsi512_ps(nearest)));
}
SWARMSIM_AVX512 inline __m128i nearestKeys(__m512i nearest) {
  const __m512i pick = _mm512_setr_epi32(0, 4, 8, 12, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  return _mm512_castsi512_si128(_mm512_permutexvar_epi32(pick, nearest));
}

}  // namespace

bool laneWalkSupported() {
  static const bool supported = __builtin_cpu_supports("avx512f");
  return supported;
}

namespace {

// the shared parts of a walk: the grid, the stream and where it is, the answers
struct Stream {
  const LaneGrid& grid;
  const LaneRays& rays;
  const LaneHits& out;
  int n;
  int next;  // the stream's next ray
  float range;
};

// four rays in flight: ray b's state in lane b of the 4-lane vectors, and spread over block b
// of the 16-lane ones
struct Flight {
  // which ray of the stream (-1: none), and the walk (cell, signs, the group's line,
  // borders, steps, near a wall)
  __m128i ray, cx, cy, sx, sy, line, nearWall;
  __m128 nextX, nextY, stepX, stepY;
  // origin, direction and skipped key spread over each ray's block; each ray's nearest disc
  // so far as one 64-bit number (nearestOf), in both halves of its block
  __m512 OX, OY, DX, DY;
  __m512i IGNORE, NEAREST;
  unsigned stopped;  // rays whose walk is over (at first: none in flight)

  SWARMSIM_AVX512 void start() {
    ray = _mm_set1_epi32(-1);
    cx = cy = sx = sy = line = nearWall = _mm_setzero_si128();
    nextX = nextY = stepX = stepY = _mm_setzero_ps();
    OX = OY = DX = DY = _mm512_setzero_ps();
    IGNORE = _mm512_setzero_si512();
    NEAREST = _mm512_set1_epi64(-1);
    stopped = 0xF;
  }

  SWARMSIM_AVX512 bool live() const {
    return _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(ray, _mm_set1_epi32(-1)))) != 0;
  }

  // the rays that stopped give their answers and their lanes to the stream's next rays (past
  // its end: the padding, no ray)
  SWARMSIM_AVX512_INLINE void land(Stream& stream) {
    alignas(16) int32_t laneRay[kRays], laneKey[kRays], laneNear[kRays];
    alignas(16) float laneBest[kRays];
    _mm_store_si128(reinterpret_cast<__m128i*>(laneRay), ray);
    _mm_store_ps(laneBest, nearestDistances(NEAREST));
    _mm_store_si128(reinterpret_cast<__m128i*>(laneKey), nearestKeys(NEAREST));
    _mm_store_si128(reinterpret_cast<__m128i*>(laneNear), nearWall);
    for (unsigned s = stopped; s != 0; s &= s - 1) {
      const int b = __builtin_ctz(s);
      const int r = laneRay[b];
      if (r < 0) continue;
      stream.out.t[r] = laneBest[b];
      stream.out.key[r] = laneKey[b];
      stream.out.nearWall[r] = static_cast<uint8_t>(laneNear[b]);
    }
    const LaneRays& rays = stream.rays;
    const int next = stream.next;
    const __m128i at = _mm_loadu_si128(reinterpret_cast<const __m128i*>(kExpand.at[stopped]));
    const __m128i take = lanesOf(stopped);
    const __m128i fresh = _mm_add_epi32(_mm_set1_epi32(next), at);
    const __m128i none = _mm_cmpgt_epi32(fresh, _mm_set1_epi32(stream.n - 1));
    ray = _mm_blendv_epi8(ray, _mm_blendv_epi8(fresh, _mm_set1_epi32(-1), none), take);
    cx = takeInts(cx, rays.cx, next, at, take);
    cy = takeInts(cy, rays.cy, next, at, take);
    sx = takeInts(sx, rays.sx, next, at, take);
    sy = takeInts(sy, rays.sy, next, at, take);
    nextX = takeFloats(nextX, rays.nextX, next, at, take);
    nextY = takeFloats(nextY, rays.nextY, next, at, take);
    stepX = takeFloats(stepX, rays.stepX, next, at, take);
    stepY = takeFloats(stepY, rays.stepY, next, at, take);
    const __m128i first =
        _mm_mullo_epi32(_mm_add_epi32(_mm_mullo_epi32(cy, _mm_set1_epi32(stream.grid.nx)), cx),
                        _mm_set1_epi32(stream.grid.groupsPerCell));
    line = _mm_blendv_epi8(line, first, take);
    nearWall = _mm_andnot_si128(take, nearWall);
    stream.next = next + __builtin_popcount(stopped) > stream.n
                      ? stream.n
                      : next + __builtin_popcount(stopped);
    const __mmask16 blocks = blocksOf(stopped);
    const __m512i at16 = _mm512_castps_si512(spread(_mm_castsi128_ps(at)));
    OX = takeSpread(OX, rays.ox, next, at16, blocks);
    OY = takeSpread(OY, rays.oy, next, at16, blocks);
    DX = takeSpread(DX, rays.dx, next, at16, blocks);
    DY = takeSpread(DY, rays.dy, next, at16, blocks);
    IGNORE = _mm512_castps_si512(takeSpread(_mm512_castsi512_ps(IGNORE),
                                            reinterpret_cast<const float*>(rays.ignoreKey), next,
                                            at16, blocks));
    NEAREST = _mm512_mask_mov_epi32(NEAREST, blocks, _mm512_set1_epi64(nearestOf(stream.range)));
    stopped = 0;
  }

  // each ray's current group tested, then its walk one group on
  SWARMSIM_AVX512_INLINE void step(const LaneGrid& grid) {
    const __m512 zero = _mm512_setzero_ps();
    const __m512 inf = _mm512_set1_ps(__builtin_inff());
    const __m128i nx = _mm_set1_epi32(grid.nx), ny = _mm_set1_epi32(grid.ny);
    const __m128i one = _mm_set1_epi32(1);
    const __m128i live = _mm_cmpgt_epi32(ray, _mm_set1_epi32(-1));
    // each ray's current group of four discs (one cache line each) and what laneLine() says
    // of it (read lane by lane: a gather costs more here)
    const int l0 = _mm_cvtsi128_si32(line), l1 = _mm_extract_epi32(line, 1),
              l2 = _mm_extract_epi32(line, 2), l3 = _mm_extract_epi32(line, 3);
    const __m512 line0 = _mm512_load_ps(grid.groups[l0].x);
    const __m512 line1 = _mm512_load_ps(grid.groups[l1].x);
    const __m512 line2 = _mm512_load_ps(grid.groups[l2].x);
    const __m512 line3 = _mm512_load_ps(grid.groups[l3].x);
    const __m128i lines =
        _mm_setr_epi32(grid.lines[l0], grid.lines[l1], grid.lines[l2], grid.lines[l3]);
    // as x, y, r and key vectors: lanes 4b..4b+3 the discs of ray b's group
    const __m512 xy01 = _mm512_shuffle_f32x4(line0, line1, _MM_SHUFFLE(1, 0, 1, 0));
    const __m512 xy23 = _mm512_shuffle_f32x4(line2, line3, _MM_SHUFFLE(1, 0, 1, 0));
    const __m512 rk01 = _mm512_shuffle_f32x4(line0, line1, _MM_SHUFFLE(3, 2, 3, 2));
    const __m512 rk23 = _mm512_shuffle_f32x4(line2, line3, _MM_SHUFFLE(3, 2, 3, 2));
    const __m512 X = _mm512_shuffle_f32x4(xy01, xy23, _MM_SHUFFLE(2, 0, 2, 0));
    const __m512 Y = _mm512_shuffle_f32x4(xy01, xy23, _MM_SHUFFLE(3, 1, 3, 1));
    const __m512 R = _mm512_shuffle_f32x4(rk01, rk23, _MM_SHUFFLE(2, 0, 2, 0));
    const __m512i KEY =
        _mm512_castps_si512(_mm512_shuffle_f32x4(rk01, rk23, _MM_SHUFFLE(3, 1, 3, 1)));

    // the disc test of RayCaster's laneTest, operation for operation (LIMIT: each ray's nearest
    // distance so far, in all lanes of its block)
    const __m512 limit = _mm512_castsi512_ps(_mm512_shuffle_epi32(NEAREST, _MM_PERM_DDBB));
    const __m512 fx = _mm512_sub_ps(X, OX), fy = _mm512_sub_ps(Y, OY);
    const __m512 r2 = _mm512_mul_ps(R, R);
    const __m512 across = _mm512_sub_ps(_mm512_mul_ps(fx, DY), _mm512_mul_ps(fy, DX));
    const __m512 disc = _mm512_sub_ps(r2, _mm512_mul_ps(across, across));
    const __m512 outside =
        _mm512_sub_ps(_mm512_add_ps(_mm512_mul_ps(fx, fx), _mm512_mul_ps(fy, fy)), r2);
    const __m512 along = _mm512_add_ps(_mm512_mul_ps(fx, DX), _mm512_mul_ps(fy, DY));
    const __mmask16 inside = _mm512_cmp_ps_mask(outside, zero, _CMP_LE_OS);
    const __mmask16 ahead =
        _mm512_cmp_ps_mask(along, zero, _CMP_GT_OS) & _mm512_cmp_ps_mask(disc, zero, _CMP_GE_OS);
    const __mmask16 inRange = _mm512_cmp_ps_mask(_mm512_add_ps(along, R), zero, _CMP_GE_OS) &
                              _mm512_cmp_ps_mask(_mm512_sub_ps(along, R), limit, _CMP_LE_OS);
    const __mmask16 self = _mm512_cmpeq_epi32_mask(KEY, IGNORE);
    const __mmask16 hit = static_cast<__mmask16>(~self & (inside | ahead) & inRange);
    // the entry distance (0 from inside), +inf for the discs missed
    const __m512 entry = _mm512_div_ps(outside, _mm512_add_ps(along, _mm512_sqrt_ps(disc)));
    const __m512 t = _mm512_mask_mov_ps(inf, hit, _mm512_mask_mov_ps(entry, inside, zero));
    // each ray's nearest of its four and of what it met before, ties to the lowest key: the
    // smallest (distance bits, key) pair as one 64-bit number
    const __m512i tBits = _mm512_castps_si512(t);
    __m512i pairs = _mm512_min_epu64(_mm512_unpacklo_epi32(KEY, tBits),   // discs 0, 1
                                     _mm512_unpackhi_epi32(KEY, tBits));  // discs 2, 3
    pairs = _mm512_min_epu64(pairs, _mm512_shuffle_epi32(pairs, _MM_PERM_BADC));
    NEAREST = _mm512_min_epu64(NEAREST, pairs);

    // the walk (Walk::step): the cell's next group, else the next cell, found without the
    // nearest hit (so the next loads need not wait for this group's test); then the stop:
    // when the cell is done and the nearest hit comes no later than its exit, or on leaving
    // the grid (near a wall). A ray that stopped is replaced before its next cell is read.
    nearWall = _mm_or_si128(nearWall, _mm_srli_epi32(lines, 16));
    const __m128i more = _mm_cmpeq_epi32(_mm_and_si128(lines, one), one);
    const __m128 exit = _mm_min_ps(nextX, nextY);
    const __m128i acrossX = _mm_andnot_si128(more, _mm_castps_si128(_mm_cmplt_ps(nextX, nextY)));
    const __m128i acrossY = _mm_andnot_si128(_mm_or_si128(more, acrossX), live);
    nextX = _mm_blendv_ps(nextX, _mm_add_ps(nextX, stepX), _mm_castsi128_ps(acrossX));
    nextY = _mm_blendv_ps(nextY, _mm_add_ps(nextY, stepY), _mm_castsi128_ps(acrossY));
    cx = _mm_add_epi32(cx, _mm_and_si128(sx, acrossX));
    cy = _mm_add_epi32(cy, _mm_and_si128(sy, acrossY));
    const __m128i beyond = _mm_or_si128(_mm_or_si128(_mm_cmplt_epi32(cx, _mm_setzero_si128()),
                                                     _mm_cmpgt_epi32(cx, _mm_sub_epi32(nx, one))),
                                        _mm_or_si128(_mm_cmplt_epi32(cy, _mm_setzero_si128()),
                                                     _mm_cmpgt_epi32(cy, _mm_sub_epi32(ny, one))));
    // (a ray outside the grid is put back at a cell of it, so the loads stay in bounds)
    cx = _mm_andnot_si128(beyond, cx);
    cy = _mm_andnot_si128(beyond, cy);
    line = _mm_blendv_epi8(_mm_mullo_epi32(_mm_add_epi32(_mm_mullo_epi32(cy, nx), cx),
                                           _mm_set1_epi32(grid.groupsPerCell)),
                           _mm_add_epi32(line, one), more);
    const __m128 best = nearestDistances(NEAREST);
    const __m128i done = _mm_andnot_si128(more, _mm_castps_si128(_mm_cmple_ps(best, exit)));
    const __m128i left = _mm_andnot_si128(done, beyond);
    nearWall = _mm_or_si128(nearWall, _mm_and_si128(left, one));
    stopped = static_cast<unsigned>(
        _mm_movemask_ps(_mm_castsi128_ps(_mm_and_si128(live, _mm_or_si128(done, left)))));
  }
};

}  // namespace

SWARMSIM_AVX512 void laneStarts(float cell, float inverse, int nx, int ny, const float* ox,
                                const float* oy, const float* dx, const float* dy, int n,
                                const LaneStarts& out) {
  const __m512 zero = _mm512_setzero_ps(), inf = _mm512_set1_ps(__builtin_inff());
  const __m512 side = _mm512_set1_ps(cell), inv = _mm512_set1_ps(inverse);
  const __m512i lastX = _mm512_set1_epi32(nx - 1), lastY = _mm512_set1_epi32(ny - 1);
  const __m512i none = _mm512_setzero_si512(), up = _mm512_set1_epi32(1);
  const __m512i down = _mm512_set1_epi32(-1);
  for (int q = 0; q < n; q += 16) {
    const __mmask16 m =
        n - q >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << (n - q)) - 1u);
    const __m512 x = _mm512_maskz_loadu_ps(m, ox + q), y = _mm512_maskz_loadu_ps(m, oy + q);
    const __m512 ux = _mm512_maskz_loadu_ps(m, dx + q), uy = _mm512_maskz_loadu_ps(m, dy + q);
    // the cell holding the origin, clamped to the grid (CellLayout::cellX, cellY)
    const __m512i cx =
        _mm512_min_epi32(_mm512_max_epi32(_mm512_cvttps_epi32(_mm512_mul_ps(x, inv)), none), lastX);
    const __m512i cy =
        _mm512_min_epi32(_mm512_max_epi32(_mm512_cvttps_epi32(_mm512_mul_ps(y, inv)), none), lastY);
    // the signs, the first borders and the steps (+inf along an axis not moved on)
    const __mmask16 ahead = _mm512_cmp_ps_mask(ux, zero, _CMP_GT_OS);
    const __mmask16 below = _mm512_cmp_ps_mask(uy, zero, _CMP_GT_OS);
    const __m512i borderX = _mm512_mask_add_epi32(cx, ahead, cx, up);
    const __m512i borderY = _mm512_mask_add_epi32(cy, below, cy, up);
    const __m512 crossX =
        _mm512_div_ps(_mm512_sub_ps(_mm512_mul_ps(_mm512_cvtepi32_ps(borderX), side), x), ux);
    const __m512 crossY =
        _mm512_div_ps(_mm512_sub_ps(_mm512_mul_ps(_mm512_cvtepi32_ps(borderY), side), y), uy);
    const __m512 spanX = _mm512_div_ps(side, _mm512_abs_ps(ux));
    const __m512 spanY = _mm512_div_ps(side, _mm512_abs_ps(uy));
    const __mmask16 stillX = _mm512_cmp_ps_mask(ux, zero, _CMP_EQ_OQ);
    const __mmask16 stillY = _mm512_cmp_ps_mask(uy, zero, _CMP_EQ_OQ);
    _mm512_mask_storeu_epi32(out.cx + q, m, cx);
    _mm512_mask_storeu_epi32(out.cy + q, m, cy);
    _mm512_mask_storeu_epi32(out.sx + q, m, _mm512_mask_mov_epi32(down, ahead, up));
    _mm512_mask_storeu_epi32(out.sy + q, m, _mm512_mask_mov_epi32(down, below, up));
    _mm512_mask_storeu_ps(out.nextX + q, m, _mm512_mask_mov_ps(crossX, stillX, inf));
    _mm512_mask_storeu_ps(out.nextY + q, m, _mm512_mask_mov_ps(crossY, stillY, inf));
    _mm512_mask_storeu_ps(out.stepX + q, m, _mm512_mask_mov_ps(spanX, stillX, inf));
    _mm512_mask_storeu_ps(out.stepY + q, m, _mm512_mask_mov_ps(spanY, stillY, inf));
  }
}

SWARMSIM_AVX512 void laneWalk(const LaneGrid& grid, const LaneRays& rays, int n, float range,
                              const LaneHits& out) {
  // two flights of four rays, their steps interleaved: two independent chains of loads and
  // tests for the processor to overlap
  Stream stream{grid, rays, out, n, 0, range};
  Flight flights[kFlights];
  for (Flight& f : flights) f.start();
  for (;;) {
    bool any = false;
    for (Flight& f : flights) {
      if (f.stopped != 0) f.land(stream);
      any |= f.live();
    }
    if (!any) break;
    for (Flight& f : flights) f.step(grid);
  }
}

#else

bool laneWalkSupported() {
  return false;
}
void laneStarts(float, float, int, int, const float*, const float*, const float*, const float*, int,
                const LaneStarts&) {}
void laneWalk(const LaneGrid&, const LaneRays&, int, float, const LaneHits&) {}

#endif

}  // namespace swarmsim
