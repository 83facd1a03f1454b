// Numerical policy that depends on the scalar type, in one place.
#ifndef CHUTEDYN_NUMERICS_HPP
#define CHUTEDYN_NUMERICS_HPP

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#include "chutedyn/detail/lane_traits.hpp"

namespace chutedyn {

// Whether the FPU computes with subnormal numbers in hardware at the cost
// of normal ones: the Arm M-profile FPUs do for the precisions they
// implement (__ARM_FP bit 2: single, bit 3: double). In their default
// full-compliance mode subnormal operands and results are handled in
// hardware, and every VFP data-processing instruction has a fixed cycle
// count (Cortex-M4 and M7 technical reference manuals); there is no
// microcode assist as on x86.
#if defined(__ARM_ARCH_PROFILE) && defined(__ARM_FP)
#if __ARM_ARCH_PROFILE == 'M'
#define CHUTEDYN_DETAIL_M_FPU_BITS (__ARM_FP)
#endif
#endif
#ifndef CHUTEDYN_DETAIL_M_FPU_BITS
#define CHUTEDYN_DETAIL_M_FPU_BITS 0
#endif

// Per scalar: float, double, or lanes of either (their element's policy,
// lane by lane).
template <typename Scalar>
struct Numerics {
  using Element = typename detail::LaneTraits<Scalar>::Element;
  static_assert(std::is_same_v<Element, float> || std::is_same_v<Element, double>,
                "chutedyn supports float and double");

  // |cos theta| below this is the Euler-angle singularity (MODEL.md section 1).
  static constexpr Element euler_cos_limit =
      std::is_same_v<Element, float> ? Element(1e-4) : Element(1e-6);

  // State components whose magnitude is below this are read by the
  // right-hand side as exactly zero.
  //
  // Why: a long symmetric descent decays the lateral states geometrically;
  // once their squares and products reach subnormal numbers every operation
  // on them costs extra cycles on x86 (a microcode assist per operation;
  // lib/docs/implementation.md has the measured slow-down).
  // Reading tiny inputs as zero makes their derivatives exactly zero, so a
  // decaying component stops where it is (below the limit) instead of
  // creeping on into subnormals, and every intermediate stays normal: a
  // product of four inputs at the limit, times the step factors (~1e-4), is
  // float 1e-32 * 1e-4 = 1e-36 > 1.2e-38 and double 1e-120 * 1e-4 > 2.2e-308.
  // The state itself is never altered. The limits are far below anything
  // physical (1e-8 m/s, rad or m) and, for float, below the resolution of the
  // O(1) states next to them; motion slower than the limit per second is
  // ignored, which bounds the loss to limit * time.
  // The air-relative velocities need no flush of their own: they are the
  // (flushed) body velocities minus the wind in body axes, and a difference
  // of two normal numbers is either exactly zero or at least an ulp of the
  // larger, so a velocity converging on the wind's never becomes subnormal.
  static constexpr Element input_flush_limit =
      std::is_same_v<Element, float> ? Element(1e-8) : Element(1e-30);

  // Whether the flush is done. Where the FPU handles subnormals at full
  // speed (an Arm M-profile core with this precision in hardware) it would
  // only cost instructions, so it is off there; everywhere else on. CHUTEDYN_FLUSH_TINY_INPUTS=0 or
  // 1 overrides. The only visible difference: with the flush off, a decaying component goes on
  // decaying below the limit instead of stopping there.
#ifdef CHUTEDYN_FLUSH_TINY_INPUTS
  static constexpr bool flush_inputs = CHUTEDYN_FLUSH_TINY_INPUTS != 0;
#else
  static constexpr bool flush_inputs =
      (CHUTEDYN_DETAIL_M_FPU_BITS & (std::is_same_v<Element, float> ? 4 : 8)) == 0;
#endif

  // An input of the right-hand side as the model reads it.
  static Scalar input(Scalar x) {
    if constexpr (flush_inputs) {
      using std::abs;
      return choose(abs(x) < Scalar(input_flush_limit), Scalar(0), x);
    } else {
      return x;
    }
  }

  // The larger of two numbers that are not NaN. Where the FPU has VMAXNM
  // for this precision (FPv5: the Cortex-M7's, __ARM_FP bit 3 on an
  // ARMv7E-M core, or an ARMv8 FPU) std::fmax is that one instruction;
  // elsewhere std::max (a compare and a select, or x86's maxss / maxsd)
  // is cheaper than fmax's NaN handling.
  static Scalar larger(Scalar a, Scalar b) {
    if constexpr (kVmaxnm) {
      return std::fmax(a, b);
    } else {
      return a < b ? b : a;
    }
  }

 private:
#if defined(__ARM_FEATURE_NUMERIC_MAXMIN) || \
    (defined(__ARM_ARCH_7EM__) && ((CHUTEDYN_DETAIL_M_FPU_BITS & 8) != 0))
  static constexpr bool kVmaxnm = true;
#else
  static constexpr bool kVmaxnm = false;
#endif
};

}  // namespace chutedyn

#endif  // CHUTEDYN_NUMERICS_HPP
