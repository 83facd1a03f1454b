// The project's own seeded pseudo-random numbers: a seed gives the same
// sequence on every platform and standard library (std::mt19937 would, but
// std::normal_distribution is implementation-defined, and the C library's
// log and cos differ in the last bits between machines).
//
// Integers: xoshiro128** 1.1 (Blackman and Vigna), 32-bit words so it is
// cheap on a Cortex-M, seeded through splitmix64 as its authors recommend.
// Normal variates: Box-Muller from two uniforms, with the logarithm and the
// sine and cosine of chutedyn::det (deterministic_math.hpp): a fixed number
// of operations per pair, no rejection loop, so the cost is constant.
#ifndef CHUTEDYN_RANDOM_HPP
#define CHUTEDYN_RANDOM_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "chutedyn/math/deterministic_math.hpp"

namespace chutedyn {

// splitmix64: expands a 64-bit seed into well-mixed words.
struct SplitMix64 {
  std::uint64_t state = 0;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
};

class Xoshiro128StarStar {
 public:
  explicit Xoshiro128StarStar(std::uint64_t seed = 0) { seed_with(seed); }

  void seed_with(std::uint64_t seed) {
    SplitMix64 sm{seed};
    const std::uint64_t a = sm.next(), b = sm.next();
    s_[0] = static_cast<std::uint32_t>(a);
    s_[1] = static_cast<std::uint32_t>(a >> 32);
    s_[2] = static_cast<std::uint32_t>(b);
    s_[3] = static_cast<std::uint32_t>(b >> 32);
    // splitmix64 never gives two zero words in a row for all four, but be
    // certain: the all-zero state is the generator's only fixed point.
    if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0u) s_[0] = 1u;
  }

  std::uint32_t next() {
    const std::uint32_t result = rotl(s_[1] * 5u, 7) * 9u;
    const std::uint32_t t = s_[1] << 9;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 11);
    return result;
  }

 private:
  static std::uint32_t rotl(std::uint32_t x, int k) { return (x << k) | (x >> (32 - k)); }
  std::uint32_t s_[4] = {1u, 0u, 0u, 0u};

 public:
  // The generator's position, for snapshots (snapshot.hpp).
  template <class Archive>
  void serialize_state(Archive& a) {
    a(s_);
  }
};

// Uniform in [0, 1) with the scalar's full mantissa (24 or 53 bits).
template <typename Scalar>
Scalar uniform01(Xoshiro128StarStar& g) {
  if constexpr (std::is_same_v<Scalar, float>) {
    return static_cast<float>(g.next() >> 8) * 0x1.0p-24f;
  } else {
    const std::uint64_t hi = g.next() >> 5, lo = g.next() >> 6;  // 27 + 26 bits
    return static_cast<double>((hi << 26) | lo) * 0x1.0p-53;
  }
}

// Two independent standard normal variates.
template <typename Scalar>
void normal_pair(Xoshiro128StarStar& g, Scalar& z0, Scalar& z1) {
  const Scalar u1 = Scalar(1) - uniform01<Scalar>(g);  // (0, 1]: the log is finite
  const Scalar u2 = uniform01<Scalar>(g);
  const Scalar radius = std::sqrt(Scalar(-2) * det::log(u1));
  Scalar s = 0, c = 0;
  det::sincos_turn(u2, s, c);
  z0 = radius * c;
  z1 = radius * s;
}

}  // namespace chutedyn

#endif  // CHUTEDYN_RANDOM_HPP
