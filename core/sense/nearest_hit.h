// nearest_hit.h — the nearest hit along a ray so far, with the tie rule both casters share.
#pragma once

#include <cstdint>

namespace swarmsim {

// rank orders ties at the same distance: wall 0, robot 1, token 2, nothing 3; then the lowest
// index. T is float in the fast caster and double in the exact reference.
template <class T>
struct NearestHit {
  T t;
  int rank = 3;
  int32_t index = -1;
  void offer(T at, int kindRank, int32_t i) {
    if (at < t || (at == t && (kindRank < rank || (kindRank == rank && i < index)))) {
      t = at;
      rank = kindRank;
      index = i;
    }
  }
};

}  // namespace swarmsim
