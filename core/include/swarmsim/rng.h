// swarmsim/rng.h — deterministic random streams.
//
// One master seed per run. Every robot and every subsystem draws from its own stream, derived
// from (master seed, stream kind, index) by SplitMix64 hashing, so a run does not depend on
// iteration order or thread count. The generator is xoshiro256**; the distributions are our
// own (not <random>'s, whose output differs between standard libraries).
#pragma once

#include <cmath>
#include <cstdint>

namespace swarmsim {

// the kinds of stream; a new subsystem gets a new number, never a reused one.
enum class StreamKind : uint64_t {
  RobotPlacement = 1,
  TokenPlacement = 2,
  Robot = 3,          // one per robot, handed to its controller
  PluginWorld = 4,    // one per plugin for world-level logic
  Engine = 5,
};

inline uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class Rng {
 public:
  Rng() : Rng(0) {}
  explicit Rng(uint64_t seed) {
    uint64_t sm = seed;
    for (auto& word : s_) word = splitmix64(sm);
  }
  // the stream (kind, index) of the run with this master seed
  static Rng stream(uint64_t masterSeed, StreamKind kind, uint64_t index = 0) {
    uint64_t h = masterSeed;
    uint64_t a = splitmix64(h);
    h ^= static_cast<uint64_t>(kind) * 0xD6E8FEB86659FD93ull;
    uint64_t b = splitmix64(h);
    h ^= index * 0xA0761D6478BD642Full;
    uint64_t c = splitmix64(h);
    return Rng(a ^ (b << 1) ^ (c << 2) ^ index);
  }

  // xoshiro256**
  uint64_t next() {
    const uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // uniform in [0, 1), 53 bits
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // uniform in [lo, hi)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // uniform integer in [0, n), n > 0 (Lemire's multiply, with rejection for exactness)
  uint64_t below(uint64_t n) {
    __extension__ using u128 = unsigned __int128;
    u128 m = static_cast<u128>(next()) * n;
    uint64_t low = static_cast<uint64_t>(m);
    if (low < n) {
      const uint64_t threshold = (0 - n) % n;
      while (low < threshold) {
        m = static_cast<u128>(next()) * n;
        low = static_cast<uint64_t>(m);
      }
    }
    return static_cast<uint64_t>(m >> 64);
  }
  // two independent standard normals from one draw of Marsaglia's polar method: FIRST is
  // normal()'s value, SECOND the one it drops (a caller that needs many can keep it)
  void normalPair(double& first, double& second) {
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double scale = std::sqrt(-2.0 * std::log(s) / s);
    first = u * scale;
    second = v * scale;
  }
  // standard normal, Marsaglia polar method (no cached second value: the stream stays simple)
  double normal() {
    double first, second;
    normalPair(first, second);
    return first;
  }
  double normal(double mean, double sd) { return mean + sd * normal(); }
  // standard normal by Marsaglia and Tsang's ziggurat (256 layers): one 64-bit draw, a
  // multiply and a compare for ~99% of values, no logarithm or square root but in the tail
  // (|z| > 3.65, 1 in 3,900) and the wedges. Exactly normal like normal(), but a different
  // sequence from the same stream (a plugin picks one and keeps it)
  double zigguratNormal();

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

// the ziggurat's layers: edge[i] the right edge of layer i (edge[0] the base layer's width as
// if it were a whole rectangle, edge[1] = kRight, edge[256] = 0), density[i] = exp(-edge[i]^2/2)
struct ZigguratLayers {
  static constexpr double kRight = 3.6541528853610088;  // where the tail begins
  static constexpr double kArea = 4.92867323399e-3;     // of every layer
  double edge[257];
  double density[257];
  ZigguratLayers() {
    const auto f = [](double x) { return std::exp(-0.5 * x * x); };
    edge[0] = kArea / f(kRight);
    edge[1] = kRight;
    for (int i = 1; i < 255; ++i) {
      edge[i + 1] = std::sqrt(-2.0 * std::log(kArea / edge[i] + f(edge[i])));
    }
    edge[256] = 0.0;
    for (int i = 0; i < 257; ++i) density[i] = f(edge[i]);
  }
  static const ZigguratLayers& get() {
    static const ZigguratLayers layers;
    return layers;
  }
};

inline double Rng::zigguratNormal() {
  const ZigguratLayers& z = ZigguratLayers::get();
  for (;;) {
    // one draw: the layer (low 8 bits), the sign (bit 8) and a 53-bit uniform (the top bits)
    const uint64_t bits = next();
    const int layer = static_cast<int>(bits & 0xFF);
    const double sign = (bits & 0x100) != 0 ? -1.0 : 1.0;
    const double x = static_cast<double>(bits >> 11) * 0x1.0p-53 * z.edge[layer];
    // inside the next layer's width: under the curve whatever the height
    if (x < z.edge[layer + 1]) return sign * x;
    if (layer == 0) {
      // the base layer beyond its rectangle: the tail past kRight (Marsaglia's method)
      double a, b;
      do {
        a = -std::log(1.0 - uniform()) / ZigguratLayers::kRight;
        b = -std::log(1.0 - uniform());
      } while (b + b < a * a);
      return sign * (ZigguratLayers::kRight + a);
    }
    // the wedge: a height within the layer, kept if under the curve
    const double height = z.density[layer] + uniform() * (z.density[layer + 1] - z.density[layer]);
    if (height < std::exp(-0.5 * x * x)) return sign * x;
  }
}

}  // namespace swarmsim
