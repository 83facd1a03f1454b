// a * b + c in one rounding (fused multiply-add) where the target does that
// in hardware, else as a product and a sum: the core writes its hot sums
// with mul_add() so that the choice is explicit and the same on every
// compiler, instead of leaving it to contraction (which the chutedyn target
// turns off, lib/CMakeLists.txt).
//
// Why: on the Cortex-M4F (float) and M7 (float and double) a fused
// multiply-add is one instruction where a product and a sum are two
// (bench/RESULTS.md has what that saves per step). Why not
// contraction: GCC then fuses wherever its cost model likes, which differs
// from compiler to compiler, and it would also fuse the turbulence's
// deterministic arithmetic (deterministic_math.hpp), whose bits must be the
// same on every IEEE machine. mul_add() is only used by the model, the
// steppers and their trigonometry.
//
// The choice, CHUTEDYN_FUSED_MULTIPLY_ADD (profile macro, CMake option of
// the same name):
//   undefined or -1: fused for a scalar whose fused multiply-add the
//                    compiler says is fast (__FP_FAST_FMAF / __FP_FAST_FMA:
//                    both Cortex-M targets' float, the M7's double, x86-64
//                    built with -mfma), else unfused (the default x86-64
//                    host and the M4F's software double);
//   1:               always fused, by std::fma (correctly rounded also
//                    where it is emulated in software, so a host built this
//                    way computes what the Cortex-M computes, slowly);
//   0:               never fused (every target rounds alike, as before).
// Determinism: a build gives the same bits every run on its target; two
// targets agree to the bit when both fuse or neither does, otherwise in
// the last bits only (the firmware's drop against the host's:
// examples/firmware/CMakeLists.txt).
#ifndef CHUTEDYN_DETAIL_FUSED_HPP
#define CHUTEDYN_DETAIL_FUSED_HPP

#include <cmath>
#include <type_traits>

#include "chutedyn/detail/lane_traits.hpp"

#ifndef CHUTEDYN_FUSED_MULTIPLY_ADD
#define CHUTEDYN_FUSED_MULTIPLY_ADD (-1)
#endif
#if CHUTEDYN_FUSED_MULTIPLY_ADD != -1 && CHUTEDYN_FUSED_MULTIPLY_ADD != 0 && \
    CHUTEDYN_FUSED_MULTIPLY_ADD != 1
#error "CHUTEDYN_FUSED_MULTIPLY_ADD must be -1 (automatic), 0 or 1"
#endif

namespace chutedyn {

namespace detail {
// Per scalar, from the setting and from what the compiler says about the
// FPU (GCC and clang predefine __FP_FAST_FMAF / __FP_FAST_FMA).
#if CHUTEDYN_FUSED_MULTIPLY_ADD == 1
inline constexpr bool kFuseFloat = true;
inline constexpr bool kFuseDouble = true;
#elif CHUTEDYN_FUSED_MULTIPLY_ADD == 0
inline constexpr bool kFuseFloat = false;
inline constexpr bool kFuseDouble = false;
#else
#ifdef __FP_FAST_FMAF
inline constexpr bool kFuseFloat = true;
#else
inline constexpr bool kFuseFloat = false;
#endif
#ifdef __FP_FAST_FMA
inline constexpr bool kFuseDouble = true;
#else
inline constexpr bool kFuseDouble = false;
#endif
#endif
}  // namespace detail

// Whether mul_add<Scalar> fuses (fixed at compile time).
template <typename Scalar>
inline constexpr bool kFusedMultiplyAdd =
    std::is_same_v<Scalar, float> ? detail::kFuseFloat : detail::kFuseDouble;

// a * b + c, fused as kFusedMultiplyAdd<Scalar> says.
template <typename Scalar>
inline Scalar mul_add(Scalar a, Scalar b, Scalar c) {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>, "float or double");
  if constexpr (kFusedMultiplyAdd<Scalar>) {
    return std::fma(a, b, c);
  } else {
    return a * b + c;
  }
}

namespace detail {
// mul_add for a scalar b (float, double or lanes), and for an Eigen vector b (scalar a): a * b + c
// as an expression, which only an unfused build may use (a fused one must
// go component by component to fuse like the targets).
template <typename Scalar, class T, class U>
inline auto mul_add_any(Scalar a, const T& b, const U& c) {
  if constexpr (std::is_arithmetic_v<T> || LaneTraits<T>::kLanes) {
    return mul_add(a, b, c);
  } else {
    static_assert(!kFusedMultiplyAdd<Scalar>, "whole-vector sums are unfused only");
    return a * b + c;
  }
}
}  // namespace detail

}  // namespace chutedyn

#endif  // CHUTEDYN_DETAIL_FUSED_HPP
