// Euler angles (3-2-1), direction cosines and the paper's attitude, eq. (4).
#ifndef CHUTEDYN_ATTITUDE_HPP
#define CHUTEDYN_ATTITUDE_HPP

#include <cmath>

#include "chutedyn/types.hpp"

namespace chutedyn {

// Sines and cosines of the three Euler angles, computed once per evaluation
// and shared by every use. The C library's: GCC merges each sin/cos pair
// into one sincos call, which measured cheaper than a branch-free series
// on both the host and the Cortex-M4F (bench/RESULTS.md).
template <typename Scalar>
struct EulerTrig {
  Scalar st, ct, sf, cf, sp, cp;  // theta, phi, psi

  static EulerTrig from_angles(Scalar theta, Scalar phi, Scalar psi) {
    return {std::sin(theta), std::cos(theta), std::sin(phi),
            std::cos(phi),   std::sin(psi),   std::cos(psi)};
  }
};

// C_eb: a body vector b maps to Earth axes as e = C_eb b (MODEL.md section 1).
template <typename Scalar>
Matrix3<Scalar> body_to_earth(const EulerTrig<Scalar>& e) {
  Matrix3<Scalar> c;
  c << e.ct * e.cp, e.sf * e.st * e.cp - e.cf * e.sp, e.cf * e.st * e.cp + e.sf * e.sp,  //
      e.ct * e.sp, e.sf * e.st * e.sp + e.cf * e.cp, e.cf * e.st * e.sp - e.sf * e.cp,   //
      -e.st, e.sf * e.ct, e.cf * e.ct;
  return c;
}

// Angle between the body z axis and the vertical, eq. (4):
// acos(cos theta cos phi), in [0, pi]. The argument is limited to [-1, 1]
// against rounding only (it is a product of two cosines).
template <typename Scalar>
Scalar attitude_rad(Scalar theta, Scalar phi) {
  Scalar c = std::cos(theta) * std::cos(phi);
  c = c > Scalar(1) ? Scalar(1) : (c < Scalar(-1) ? Scalar(-1) : c);
  return std::acos(c);
}

}  // namespace chutedyn

#endif  // CHUTEDYN_ATTITUDE_HPP
