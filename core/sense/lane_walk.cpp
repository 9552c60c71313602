// lane_walk.cpp — sixteen ray walks in one set of 16-lane vectors (AVX-512), two sets in flight.
#include "sense/lane_walk.h"

#include <stdexcept>

#include "simd/avx512_target.h"

namespace swarmsim {

bool laneWalkSupported() {
  return avx512Supported();
}

#if defined(SWARMSIM_AVX512_KERNELS)

SWARMSIM_AVX512 void laneGeometry(const LaneLayout& layout, int robots, const int32_t* id,
                                  const float* x, const float* y, const float* c, const float* s,
                                  float* ox, float* oy, float* dx, float* dy, int32_t* ignore) {
  for (int first = 0; first < layout.count; first += 16) {
    // sixteen rays of the layout at a time, each robot's in turn
    const int left = layout.count - first;
    const __mmask16 m =
        left >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << left) - 1u);
    const __m512 forward = _mm512_maskz_loadu_ps(m, layout.forward + first);
    const __m512 lateral = _mm512_maskz_loadu_ps(m, layout.lateral + first);
    const __m512 rayCos = _mm512_maskz_loadu_ps(m, layout.rayCos + first);
    const __m512 raySin = _mm512_maskz_loadu_ps(m, layout.raySin + first);
    for (int i = 0; i < robots; ++i) {
      const int q = i * layout.count + first;
      const __m512 px = _mm512_set1_ps(x[i]), py = _mm512_set1_ps(y[i]);
      const __m512 hc = _mm512_set1_ps(c[i]), hs = _mm512_set1_ps(s[i]);
      // castFan's geometry, operation for operation
      _mm512_mask_storeu_ps(
          ox + q, m,
          _mm512_sub_ps(_mm512_add_ps(px, _mm512_mul_ps(forward, hc)), _mm512_mul_ps(lateral, hs)));
      _mm512_mask_storeu_ps(
          oy + q, m,
          _mm512_add_ps(_mm512_add_ps(py, _mm512_mul_ps(forward, hs)), _mm512_mul_ps(lateral, hc)));
      _mm512_mask_storeu_ps(dx + q, m,
                            _mm512_sub_ps(_mm512_mul_ps(hc, rayCos), _mm512_mul_ps(hs, raySin)));
      _mm512_mask_storeu_ps(dy + q, m,
                            _mm512_add_ps(_mm512_mul_ps(hs, rayCos), _mm512_mul_ps(hc, raySin)));
      _mm512_mask_storeu_epi32(ignore + q, m, _mm512_set1_epi32(RayGrid::robotKey(id[i])));
    }
  }
}

SWARMSIM_AVX512 void laneStarts(float cell, float inverse, int nx, int ny, const float* ox,
                                const float* oy, const float* dx, const float* dy, int n,
                                const LaneStarts& out) {
  const __m512 zero = _mm512_setzero_ps(), inf = _mm512_set1_ps(__builtin_inff());
  const __m512 side = _mm512_set1_ps(cell), inv = _mm512_set1_ps(inverse);
  const __m512i lastX = _mm512_set1_epi32(nx - 1), lastY = _mm512_set1_epi32(ny - 1);
  const __m512i none = _mm512_setzero_si512(), up = _mm512_set1_epi32(1);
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
    // the first borders and the steps (+inf along an axis not moved on)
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
    _mm512_mask_storeu_ps(out.nextX + q, m, _mm512_mask_mov_ps(crossX, stillX, inf));
    _mm512_mask_storeu_ps(out.nextY + q, m, _mm512_mask_mov_ps(crossY, stillY, inf));
    _mm512_mask_storeu_ps(out.stepX + q, m, _mm512_mask_mov_ps(spanX, stillX, inf));
    _mm512_mask_storeu_ps(out.stepY + q, m, _mm512_mask_mov_ps(spanY, stillY, inf));
  }
}

namespace {

// a nearest hit as one 64-bit number: the distance's bits above the key. Distances are >= 0,
// whose bits order as the floats do, so the smallest number is the nearest hit, ties to the
// lowest key (walls 0 < robots 1 < tokens 2 < nothing 3, then the index: NearestHit's rule)
inline int64_t nearestOf(float distance) {
  return static_cast<int64_t>(
      (static_cast<uint64_t>(__builtin_bit_cast(uint32_t, distance)) << 32) |
      static_cast<uint32_t>(kNothingKey));
}

// a 4-bit mask of rays as the 16-bit mask of their blocks
constexpr uint16_t kBlocksOf[16] = {0x0000, 0x000F, 0x00F0, 0x00FF, 0x0F00, 0x0F0F, 0x0FF0, 0x0FFF,
                                    0xF000, 0xF00F, 0xF0F0, 0xF0FF, 0xFF00, 0xFF0F, 0xFFF0, 0xFFFF};
SWARMSIM_AVX512_INLINE __mmask16 blocksOf(unsigned rays) {
  return static_cast<__mmask16>(kBlocksOf[rays & 0xFu]);
}

// four floats from each of A, B, C, D as one vector, A's in block 0. Inserted from memory,
// not loaded whole and shuffled: the shuffles share two of the four vector pipes, which the
// walk's steps keep busy (AMD Zen 4: senseInRun 4.5-5.5% faster than eight shuffles)
SWARMSIM_AVX512_INLINE __m512 quarters(const float* a, const float* b, const float* c,
                                       const float* d) {
  const __m512 ab = _mm512_insertf32x4(_mm512_castps128_ps512(_mm_load_ps(a)), _mm_load_ps(b), 1);
  return _mm512_insertf32x4(_mm512_insertf32x4(ab, _mm_load_ps(c), 2), _mm_load_ps(d), 3);
}

// the answers of landed rays, in landing order, until written to LaneHits (Stream::flush)
inline constexpr int kLogSize = 64;
struct AnswerLog {
  // (a constructor of its own, so that the stream's {} leaves the arrays unwritten instead of
  // zeroing 1.3 KB per walk)
  AnswerLog() {}
  alignas(64) int32_t ray[kLogSize + 16];
  alignas(64) float t[kLogSize + 16];
  alignas(64) int32_t key[kLogSize + 16];
  alignas(64) int32_t nearWall[kLogSize + 16];
  int count = 0;
};

// the shared parts of a walk: the grid, the stream and where it is, the answers
struct Stream {
  const LaneGrid& grid;
  const LaneRays& rays;
  const LaneHits& out;
  int n;
  int next;  // the stream's next ray
  float range;
  AnswerLog log;

  // the logged answers written to their rays
  void flush() {
    for (int i = 0; i < log.count; ++i) {
      const int r = log.ray[i];
      out.t[r] = log.t[i];
      out.key[r] = log.key[i];
      out.nearWall[r] = static_cast<uint8_t>(log.nearWall[i]);
    }
    log.count = 0;
  }
};

// sixteen rays in flight, ray slot s in lane s of the 16-lane state. Their discs are tested
// four rays at a time: test group g holds slots 4g..4g+3, slot 4g + b in block b (four lanes,
// one per disc of the ray's current group), and keeps each ray's nearest hit as one 64-bit
// number (nearestOf) in both halves of its block.
struct Flight {
  // which ray of the stream (-1: none), the walk (cell, the group's line, borders, steps),
  // origin, direction, skipped key
  __m512i ray, cx, cy, line, ignore;
  __m512 nextX, nextY, stepX, stepY, ox, oy, dx, dy;
  __m512i nearest[4];  // per test group
  __mmask16 stopped;   // slots whose walk is over (at first: all, none in flight)
  // (as masks, not vectors, so that fewer vectors spill: the step signs, +1 where the
  // direction is positive, else -1, as laneStarts' signs; and whether a cell walked is near
  // a wall or the ray left the grid)
  __mmask16 aheadX, aheadY, nearWall;

  // the 32-bit halves WHICH (0 the key, 1 the distance) of each slot's nearest hit, by slot
  SWARMSIM_AVX512_INLINE __m512i nearestHalves(int which) const {
    const __m512i lowIdx =
        _mm512_setr_epi32(which, 4 + which, 8 + which, 12 + which, 16 + which, 20 + which,
                          24 + which, 28 + which, 0, 0, 0, 0, 0, 0, 0, 0);
    const __m512i a = _mm512_permutex2var_epi32(nearest[0], lowIdx, nearest[1]);
    const __m512i b = _mm512_permutex2var_epi32(nearest[2], lowIdx, nearest[3]);
    const __m512i mergeIdx =
        _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23);
    return _mm512_permutex2var_epi32(a, mergeIdx, b);
  }

  SWARMSIM_AVX512_INLINE void start() {
    ray = _mm512_set1_epi32(-1);
    cx = cy = line = ignore = _mm512_setzero_si512();
    aheadX = aheadY = nearWall = 0;
    nextX = nextY = stepX = stepY = ox = oy = dx = dy = _mm512_setzero_ps();
    for (__m512i& g : nearest) g = _mm512_set1_epi64(-1);
    stopped = 0xFFFF;
  }
  SWARMSIM_AVX512_INLINE bool live() const {
    return _mm512_cmpgt_epi32_mask(ray, _mm512_set1_epi32(-1)) != 0;
  }

  // the rays that stopped give their answers and their slots to the stream's next rays (past
  // its end: the padding, no ray); CLEAR: step's
  template <bool Clear>
  SWARMSIM_AVX512_INLINE void land(Stream& stream) {
    const LaneRays& rays = stream.rays;
    const int n = stream.n;
    const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const __m512i none = _mm512_set1_epi32(-1);
    const __m512i nx = _mm512_set1_epi32(stream.grid.nx);
    const __m512i per = _mm512_set1_epi32(stream.grid.groupsPerCell);
    const __m512i fresh = _mm512_set1_epi64(nearestOf(stream.range));
    // the answers of the rays that stopped, packed onto the log
    const __mmask16 landed = stopped & _mm512_cmpgt_epi32_mask(ray, none);
    AnswerLog& log = stream.log;
    _mm512_storeu_si512(log.ray + log.count, _mm512_maskz_compress_epi32(landed, ray));
    _mm512_storeu_si512(log.t + log.count, _mm512_maskz_compress_epi32(landed, nearestHalves(1)));
    _mm512_storeu_si512(log.key + log.count, _mm512_maskz_compress_epi32(landed, nearestHalves(0)));
    _mm512_storeu_si512(log.nearWall + log.count,
                        _mm512_maskz_compress_epi32(
                            landed, _mm512_maskz_mov_epi32(nearWall, _mm512_set1_epi32(1))));
    log.count += __builtin_popcount(landed);
    if (log.count > kLogSize - 16) stream.flush();
    // the next rays, in slot order (an expansion of the stream's next entries into the slots)
    const __m512i ids = _mm512_mask_expand_epi32(
        ray, stopped, _mm512_add_epi32(iota, _mm512_set1_epi32(stream.next)));
    const __mmask16 beyondEnd = stopped & _mm512_cmpgt_epi32_mask(ids, _mm512_set1_epi32(n - 1));
    ray = _mm512_mask_mov_epi32(ids, beyondEnd, none);
#define SWARMSIM_TAKE_F(field, from) \
  field = _mm512_mask_expand_ps(field, stopped, _mm512_loadu_ps(rays.from + stream.next))
#define SWARMSIM_TAKE_I(field, from) \
  field = _mm512_mask_expand_epi32(field, stopped, _mm512_loadu_si512(rays.from + stream.next))
    SWARMSIM_TAKE_F(ox, ox);
    SWARMSIM_TAKE_F(oy, oy);
    SWARMSIM_TAKE_F(dx, dx);
    SWARMSIM_TAKE_F(dy, dy);
    if constexpr (!Clear) SWARMSIM_TAKE_I(ignore, ignoreKey);  // (unread where origins are clear)
    SWARMSIM_TAKE_I(cx, cx);
    SWARMSIM_TAKE_I(cy, cy);
    SWARMSIM_TAKE_F(nextX, nextX);
    SWARMSIM_TAKE_F(nextY, nextY);
    SWARMSIM_TAKE_F(stepX, stepX);
    SWARMSIM_TAKE_F(stepY, stepY);
#undef SWARMSIM_TAKE_F
#undef SWARMSIM_TAKE_I
    // (each in its cell's first group, near no wall yet, nothing hit within the range)
    line = _mm512_mask_mov_epi32(
        line, stopped, _mm512_mullo_epi32(_mm512_add_epi32(_mm512_mullo_epi32(cy, nx), cx), per));
    nearWall = static_cast<__mmask16>(nearWall & ~stopped);
    aheadX = _mm512_cmp_ps_mask(dx, _mm512_setzero_ps(), _CMP_GT_OS);
    aheadY = _mm512_cmp_ps_mask(dy, _mm512_setzero_ps(), _CMP_GT_OS);
    for (int g = 0; g < 4; ++g) {
      nearest[g] = _mm512_mask_mov_epi32(nearest[g], blocksOf((stopped >> (4 * g)) & 0xFu), fresh);
    }
    stream.next += __builtin_popcount(stopped);
    if (stream.next > n) stream.next = n;
  }

  // each ray's current WIDTH groups tested (1, or 2: a pair, the cell's groups 2k and 2k + 1),
  // then its walk that many groups on (CLEAR: laneWalk's clearOrigins; SHARED: the grid's
  // sharedRadii, SceneGuarantees')
  template <bool Clear, bool Shared, int Width>
  SWARMSIM_AVX512_INLINE void step(const LaneGrid& grid) {
    const __m512 zero = _mm512_setzero_ps();
    const __m512 inf = _mm512_set1_ps(__builtin_inff());
    const __m512i one = _mm512_set1_epi32(1);
    const __m512i nx = _mm512_set1_epi32(grid.nx), lastX = _mm512_set1_epi32(grid.nx - 1);
    const __m512i lastY = _mm512_set1_epi32(grid.ny - 1);
    const __m512i per = _mm512_set1_epi32(grid.groupsPerCell);
    const __m512i none = _mm512_set1_epi32(-1);

    const __mmask16 live = _mm512_cmpgt_epi32_mask(ray, none);

    // each ray's current group (one cache line; a pair: two, the cell's groups come in pairs)
    // and what LaneIndex::word() says of the last of them
    alignas(64) int32_t lineAt[16];
    _mm512_store_si512(lineAt, line);
    const __m512i info = _mm512_i32gather_epi32(
        Width == 1 ? line : _mm512_add_epi32(line, _mm512_set1_epi32(Width - 1)), grid.lines, 4);
    for (int g = 0; g < 4; ++g) {
      // ray 4g + b's origin, direction and skipped key over block b
      const __m512i spread =
          _mm512_add_epi32(_mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3),
                           _mm512_set1_epi32(4 * g));
      const __m512 OX = _mm512_permutexvar_ps(spread, ox);
      const __m512 OY = _mm512_permutexvar_ps(spread, oy);
      const __m512 DX = _mm512_permutexvar_ps(spread, dx);
      const __m512 DY = _mm512_permutexvar_ps(spread, dy);
      [[maybe_unused]] __m512i IGNORE;
      if constexpr (!Clear) IGNORE = _mm512_permutexvar_epi32(spread, ignore);
      const RayGrid::Group* const at[4] = {
          grid.groups + lineAt[4 * g], grid.groups + lineAt[4 * g + 1],
          grid.groups + lineAt[4 * g + 2], grid.groups + lineAt[4 * g + 3]};
      for (int h = 0; h < Width; ++h) {
        // the four rays' groups as x, y, r and key vectors, ray 4g + b's in block b
        const RayGrid::Group& g0 = at[0][h];
        const RayGrid::Group& g1 = at[1][h];
        const RayGrid::Group& g2 = at[2][h];
        const RayGrid::Group& g3 = at[3][h];
        const __m512 X = quarters(g0.x, g1.x, g2.x, g3.x);
        const __m512 Y = quarters(g0.y, g1.y, g2.y, g3.y);
        const __m512i KEY = _mm512_castps_si512(quarters(
            reinterpret_cast<const float*>(g0.key), reinterpret_cast<const float*>(g1.key),
            reinterpret_cast<const float*>(g2.key), reinterpret_cast<const float*>(g3.key)));
        // the squared radii: by rank where the grid's are shared (a robot's key is below every
        // token's; an empty lane's NaN centre fails whatever its radius), which saves the
        // loads and inserts of the radii (senseInRun, median of 9 paired ratios: wander
        // 1.016-1.027 faster, mEDEA_rf within 1-3% either way)
        __m512 r2;
        if constexpr (Shared) {
          const __mmask16 robots =
              _mm512_cmplt_epi32_mask(KEY, _mm512_set1_epi32(kTokenRank << RayGrid::kRankShift));
          r2 = _mm512_mask_blend_ps(robots, _mm512_set1_ps(grid.tokenR2),
                                    _mm512_set1_ps(grid.robotR2));
        } else {
          const __m512 R = quarters(g0.r, g1.r, g2.r, g3.r);
          r2 = _mm512_mul_ps(R, R);
        }
        // the disc test of rayDisc (ray_disc.h), operation for operation, but without its cut
        // to the ray's nearest so far (along - r <= limit, along + r >= 0; the one-ray walk
        // uses it to skip the square root): a disc beyond that limit enters beyond it too (its
        // entry is at least along - r), which the minimum below drops, and from inside a disc
        // along is at least -r; so the same nearest hits, 4-7% faster (senseLive). (Only an
        // entry rounded below along - r, within an ulp of a limit that along - r exceeds,
        // could differ.)
        const __m512 fx = _mm512_sub_ps(X, OX), fy = _mm512_sub_ps(Y, OY);
        const __m512 across = _mm512_sub_ps(_mm512_mul_ps(fx, DY), _mm512_mul_ps(fy, DX));
        const __m512 disc = _mm512_sub_ps(r2, _mm512_mul_ps(across, across));
        const __m512 along = _mm512_add_ps(_mm512_mul_ps(fx, DX), _mm512_mul_ps(fy, DY));
        const __m512 entry = _mm512_sub_ps(along, _mm512_sqrt_ps(disc));
        // (nor its tests that the line meets the disc, disc >= 0, and that the disc lies
        // ahead, along > 0, where the origin is outside it: where the line misses, the square
        // root is the processor's default NaN, and behind the origin the entry is negative
        // (along <= 0 from outside leaves along^2 > disc, so along - sqrt(disc) < 0); both
        // have the sign bit set, which makes the entry's bits larger than every distance, so
        // the minimum drops them as it drops the +inf of the ray's own robot)
        __m512 t = entry;
        if constexpr (!Clear) {
          // 0 from inside a disc (along^2 + across^2 <= r^2, as along^2 <= disc), and +inf
          // for the ray's own robot. (Where the origins are clear, the only disc holding one
          // is its own robot's, whose entry is then negative: dropped like the rest)
          const __mmask16 inside =
              _mm512_cmp_ps_mask(_mm512_mul_ps(along, along), disc, _CMP_LE_OS);
          const __mmask16 self = _mm512_cmpeq_epi32_mask(KEY, IGNORE);
          t = _mm512_mask_mov_ps(_mm512_mask_mov_ps(entry, inside, zero), self, inf);
        }
        // the ray's nearest of its four and of what it met before, as one 64-bit minimum
        const __m512i tBits = _mm512_castps_si512(t);
        __m512i pairs =
            _mm512_min_epu64(_mm512_unpacklo_epi32(KEY, tBits), _mm512_unpackhi_epi32(KEY, tBits));
        pairs = _mm512_min_epu64(pairs, _mm512_shuffle_epi32(pairs, _MM_PERM_BADC));
        nearest[g] = _mm512_min_epu64(nearest[g], pairs);
      }
    }

    // the walk (Walk::step): the cell's next group, else the next cell, found without the
    // nearest hit (so the next loads need not wait for this step's tests); then the stop:
    // when the cell is done and the nearest hit comes no later than its exit, or on leaving
    // the grid (near a wall; put back at a cell of it so that loads stay in bounds)
    nearWall =
        static_cast<__mmask16>(nearWall | _mm512_test_epi32_mask(info, _mm512_set1_epi32(1 << 16)));
    const __mmask16 more = _mm512_test_epi32_mask(info, one);
    const __m512 exit = _mm512_min_ps(nextX, nextY);
    const __mmask16 acrossX =
        static_cast<__mmask16>(live & ~more & _mm512_cmp_ps_mask(nextX, nextY, _CMP_LT_OS));
    const __mmask16 acrossY = static_cast<__mmask16>(live & ~more & ~acrossX);
    nextX = _mm512_mask_add_ps(nextX, acrossX, nextX, stepX);
    nextY = _mm512_mask_add_ps(nextY, acrossY, nextY, stepY);
    cx = _mm512_mask_add_epi32(cx, static_cast<__mmask16>(acrossX & aheadX), cx, one);
    cx = _mm512_mask_sub_epi32(cx, static_cast<__mmask16>(acrossX & ~aheadX), cx, one);
    cy = _mm512_mask_add_epi32(cy, static_cast<__mmask16>(acrossY & aheadY), cy, one);
    cy = _mm512_mask_sub_epi32(cy, static_cast<__mmask16>(acrossY & ~aheadY), cy, one);
    const __mmask16 beyond = static_cast<__mmask16>(_mm512_cmpgt_epu32_mask(cx, lastX) |
                                                    _mm512_cmpgt_epu32_mask(cy, lastY));
    cx = _mm512_maskz_mov_epi32(static_cast<__mmask16>(~beyond), cx);
    cy = _mm512_maskz_mov_epi32(static_cast<__mmask16>(~beyond), cy);
    line = _mm512_mask_add_epi32(
        _mm512_mullo_epi32(_mm512_add_epi32(_mm512_mullo_epi32(cy, nx), cx), per), more, line,
        _mm512_set1_epi32(Width));
    const __m512 best = _mm512_castsi512_ps(nearestHalves(1));
    const __mmask16 done =
        static_cast<__mmask16>(~more & _mm512_cmp_ps_mask(best, exit, _CMP_LE_OS));
    const __mmask16 left = static_cast<__mmask16>(~done & beyond);
    nearWall = static_cast<__mmask16>(nearWall | left);
    stopped = static_cast<__mmask16>(live & (done | left));
  }
};

}  // namespace

namespace {

template <bool Clear, bool Shared, int Width>
SWARMSIM_AVX512_INLINE void walkAll(const LaneGrid& grid, const LaneRays& rays, int n, float range,
                                    const LaneHits& out) {
  // two flights, their steps interleaved: two independent chains of loads and tests for the
  // processor to overlap (one is 13-15% slower, three 3-5%), as two named flights rather
  // than an array of two, so that the compiler writes out both steps and keeps more of the
  // flights in registers (5-8% faster than the array: it looped over a flight in memory)
  Stream stream{grid, rays, out, n, 0, range, {}};
  Flight first, second;
  first.start();
  second.start();
  for (;;) {
    if (first.stopped != 0) first.land<Clear>(stream);
    if (second.stopped != 0) second.land<Clear>(stream);
    if (!first.live() && !second.live()) break;
    first.step<Clear, Shared, Width>(grid);
    second.step<Clear, Shared, Width>(grid);
  }
  stream.flush();
}

template <int Width>
SWARMSIM_AVX512_INLINE void walkAllOf(const LaneGrid& grid, const LaneRays& rays, int n,
                                      float range, const LaneHits& out, bool clearOrigins) {
  if (clearOrigins && grid.sharedRadii) {
    walkAll<true, true, Width>(grid, rays, n, range, out);
  } else if (clearOrigins) {
    walkAll<true, false, Width>(grid, rays, n, range, out);
  } else if (grid.sharedRadii) {
    walkAll<false, true, Width>(grid, rays, n, range, out);
  } else {
    walkAll<false, false, Width>(grid, rays, n, range, out);
  }
}

}  // namespace

SWARMSIM_AVX512 void laneWalk(const LaneGrid& grid, const LaneRays& rays, int n, float range,
                              const LaneHits& out, bool clearOrigins) {
  if (grid.groupsPerStep == 2) {
    // (a pair never reaches past its cell: the cells' groups come in pairs)
    if (grid.groupsPerCell % 2 != 0) {
      throw std::invalid_argument("laneWalk: two groups a step need an even number a cell");
    }
    walkAllOf<2>(grid, rays, n, range, out, clearOrigins);
  } else if (grid.groupsPerStep == 1) {
    walkAllOf<1>(grid, rays, n, range, out, clearOrigins);
  } else {
    throw std::invalid_argument("laneWalk: a step tests one group of a cell or two");
  }
}

#else

void laneGeometry(const LaneLayout&, int, const int32_t*, const float*, const float*,
                  const float*, const float*, float*, float*, float*, float*, int32_t*) {}
void laneStarts(float, float, int, int, const float*, const float*, const float*, const float*, int,
                const LaneStarts&) {}
void laneWalk(const LaneGrid&, const LaneRays&, int, float, const LaneHits&, bool) {}
int laneFinish(const LaneWalls&, const float*, const float*, const float*, const float*,
               const LaneHits&, const LaneTokenTypes&, int, RayHit*, int32_t*) {
  return 0;
}

#endif

}  // namespace swarmsim
