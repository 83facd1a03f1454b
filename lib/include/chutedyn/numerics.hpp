// Numerical policy that depends on the scalar type, in one place.
#ifndef CHUTEDYN_NUMERICS_HPP
#define CHUTEDYN_NUMERICS_HPP

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

namespace chutedyn {

template <typename Scalar>
struct Numerics {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "chutedyn supports float and double");

  // |cos theta| below this is the Euler-angle singularity (MODEL.md section 1).
  static constexpr Scalar euler_cos_limit =
      std::is_same_v<Scalar, float> ? Scalar(1e-4) : Scalar(1e-6);

  // Inputs of the right-hand side (state components and air-relative
  // velocities) whose magnitude is below this are read as exactly zero.
  //
  // Why: a long symmetric descent decays the lateral states geometrically;
  // once their squares and products reach subnormal numbers every operation
  // on them costs extra cycles on x86 (measured here: a 2x slower step;
  // reported up to 30x on other machines; lib/docs/implementation.md).
  // Reading tiny inputs as zero makes their derivatives exactly zero, so a
  // decaying component stops where it is (below the limit) instead of
  // creeping on into subnormals, and every intermediate stays normal: a
  // product of four inputs at the limit, times the step factors (~1e-4), is
  // float 1e-32 * 1e-4 = 1e-36 > 1.2e-38 and double 1e-120 * 1e-4 > 2.2e-308.
  // The state itself is never altered. The limits are far below anything
  // physical (1e-8 m/s, rad or m) and, for float, below the resolution of the
  // O(1) states next to them; motion slower than the limit per second is
  // ignored, which bounds the loss to limit * time.
  static constexpr Scalar input_flush_limit =
      std::is_same_v<Scalar, float> ? Scalar(1e-8) : Scalar(1e-30);
};

// Branch-free flush: the comparison compiles to a select, not a jump, so the
// cost is the same whatever the data.
template <typename Scalar>
inline Scalar flush_tiny(Scalar x, Scalar limit) {
  return std::abs(x) < limit ? Scalar(0) : x;
}

template <typename Derived>
inline void flush_tiny_in_place(Eigen::MatrixBase<Derived>& v, typename Derived::Scalar limit) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    v(i) = flush_tiny(v(i), limit);
}

}  // namespace chutedyn

#endif  // CHUTEDYN_NUMERICS_HPP
