// heading_trig.h — the cos and sin of robot headings in degrees, as floats, the same bits on
// every machine and C library.
//
// A heading d (degrees) is split into a quarter turn q = round(d / 90) and a rest r = d - 90 q
// (exact in double, |r| <= 45), r is turned into radians and its cos and sin summed from their
// Taylor series in double (error below 1e-17 for |r| <= pi / 4), the quarter turn swaps and
// negates them, and the doubles are rounded to float. So whole quarter turns are exact (cos 90
// is 0, not 6e-17) and the floats are the correctly rounded ones except where the exact value
// lies within ~1e-16 of a tie between two floats. Plain IEEE operations in a fixed order, no
// fused multiply-add: the vector kernel (eight headings per AVX-512 vector, where the processor
// has it) gives the scalar one's bits.
#pragma once

namespace swarmsim {

// cos and sin of HEADINGDEG degrees (finite, |HEADINGDEG| < 1e17: quarter turns are counted in
// a double's whole numbers)
void headingCosSin(float headingDeg, float& c, float& s);
// the same for N headings, into C[i], S[i]
void headingCosSin(const float* headingDeg, int n, float* c, float* s);

}  // namespace swarmsim
