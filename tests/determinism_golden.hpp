// Recorded outputs of the project's random numbers and Dryden turbulence for
// fixed seeds. They were produced on x86-64 (GCC 12, glibc); the promise "a
// seed gives the same sequence on every platform" is checked by requiring
// exactly these bits on the host (random_test.cpp) and on the emulated
// Cortex-M4F and M7 (tests/target). Core headers only, so both can use it.
#ifndef CHUTEDYN_TESTS_DETERMINISM_GOLDEN_HPP
#define CHUTEDYN_TESTS_DETERMINISM_GOLDEN_HPP

#include <cstdint>
#include <cstring>

#include "chutedyn/math/random.hpp"
#include "chutedyn/wind/dryden.hpp"

namespace chutedyn::golden {

inline constexpr std::uint32_t kXoshiroSeed1[4] = {0x650941bau, 0x54d30301u, 0x25d2f321u,
                                                   0x3fabdca9u};
inline constexpr std::uint32_t kDrydenFloatBits[3] = {0xc0027eacu, 0xc016b15cu, 0x3f3084a1u};
inline constexpr std::uint64_t kDrydenDoubleBits[3] = {0xbfec98699827841eull, 0xbff90d356940354aull,
                                                       0xbff97cb8cfd848cfull};

// The recorded scenario: moderate turbulence, seed 2026, 1000 steps of
// 10 ms descending at 5 m/s from 120 m with a varying airspeed.
template <typename S>
Vector3<S> dryden_scenario() {
  DrydenConfig<S> c;
  c.seed = 2026;
  c.w20_m_s = dryden_w20_m_s<S>(TurbulenceLevel::moderate);
  c.origin_altitude_m = S(120);
  c.mean_wind_heading_rad = S(0.3);
  DrydenTurbulence<S> d(c);
  StateVector<S> y = StateVector<S>::Zero();
  for (int i = 0; i < 1000; ++i) {
    y(state::z1) = static_cast<S>(i) * S(0.05);
    d.begin_step(static_cast<S>(i) * S(0.01), S(0.01),
                 WindStepContext<S>{&y, S(7) + static_cast<S>(i % 7)});
    d.end_step(true);
  }
  return d.latest_m_s();
}

// True if the scenario reproduces the recorded bits for S.
template <typename S>
bool dryden_matches_recording() {
  const Vector3<S> v = dryden_scenario<S>();
  for (int k = 0; k < 3; ++k) {
    if constexpr (sizeof(S) == 4) {
      std::uint32_t bits;
      std::memcpy(&bits, &v(k), sizeof bits);
      if (bits != kDrydenFloatBits[k]) return false;
    } else {
      std::uint64_t bits;
      std::memcpy(&bits, &v(k), sizeof bits);
      if (bits != kDrydenDoubleBits[k]) return false;
    }
  }
  return true;
}

inline bool xoshiro_matches_recording() {
  Xoshiro128StarStar g(1);
  for (std::uint32_t expected : kXoshiroSeed1)
    if (g.next() != expected) return false;
  return true;
}

}  // namespace chutedyn::golden

#endif  // CHUTEDYN_TESTS_DETERMINISM_GOLDEN_HPP
