// ray_disc.h — the fast casters' ray-disc test, written once for one disc (float) and for four
// (simd::Float4, SSE2 or its scalar twin): the same single-precision operations in the same
// order, so every lane's distance is the one-disc test's, to the bit.
//
// castReference has its own, written independently. The AVX-512 lane walk (lane_walk.cpp)
// writes these operations sixteen lanes wide in its own form: without the cuts to the limit,
// "the line meets the disc" and "the disc is ahead", which its 64-bit minimum makes
// unnecessary, and with AVX-512 masks, which core/simd does not wrap.
#pragma once

#include <cmath>

#include "simd/float4.h"

namespace swarmsim {

namespace ray_disc_detail {
// simd::select's one-lane twin
inline float select(bool m, float a, float b) {
  return m ? a : b;
}
}  // namespace ray_disc_detail

// where a ray meets a disc (per lane for Float4), in two halves: HIT, whether it does within
// the limit (cheap, and false for most discs), then entry(), the distance along the ray where
// it enters, 0 from inside (valid where HIT holds; a square root)
template <class F>
struct RayDiscHit {
  using Mask = decltype(F{} < F{});
  Mask hit, inside;
  F along, disc;
  F entry(F zero) const {
    using ray_disc_detail::select;
    using simd::sqrt, simd::select;
    using std::sqrt;
    return select(inside, zero, along - sqrt(disc));
  }
};

// the ray from the origin along the unit direction (DX, DY) against the disc of radius R
// whose centre is (FX, FY) from the origin, up to LIMIT (a disc entered beyond it, or wholly
// behind the origin, is missed; NaN centres miss); ZERO is 0 in F
template <class F>
inline RayDiscHit<F> rayDisc(F fx, F fy, F r, F dx, F dy, F limit, F zero) {
  using Mask = typename RayDiscHit<F>::Mask;
  RayDiscHit<F> at;
  // the squared half-chord from the cross product, which keeps its precision at grazing
  const F across = fx * dy - fy * dx;
  at.disc = r * r - across * across;
  at.along = fx * dx + fy * dy;
  // a hit: the origin inside (along^2 + across^2 <= r^2, as along^2 <= disc), or the line
  // crosses the disc ahead; and the disc not wholly behind the origin nor beyond the limit
  at.inside = at.along * at.along <= at.disc;
  const Mask ahead = static_cast<Mask>((at.along > zero) & (at.disc >= zero));
  const Mask inRange = static_cast<Mask>((at.along + r >= zero) & (at.along - r <= limit));
  at.hit = static_cast<Mask>((at.inside | ahead) & inRange);
  return at;
}

}  // namespace swarmsim
