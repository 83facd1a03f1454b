// Euler angles (3-2-1), direction cosines and the paper's attitude, eq. (4).
#ifndef CHUTEDYN_ATTITUDE_HPP
#define CHUTEDYN_ATTITUDE_HPP

#include <cmath>

#include "chutedyn/math/trig.hpp"
#include "chutedyn/math/types.hpp"

namespace chutedyn {

// Sines and cosines of the three Euler angles, computed once per evaluation
// and shared by every use, by trig::sincos3 (one reduction per angle, no
// C library call; why in trig.hpp).
template <typename Scalar>
struct EulerTrig {
  Scalar st, ct, sf, cf, sp, cp;  // theta, phi, psi

  static EulerTrig from_angles(Scalar theta, Scalar phi, Scalar psi) {
    EulerTrig e;
    trig::sincos3(theta, phi, psi, e.st, e.ct, e.sf, e.cf, e.sp, e.cp);
    return e;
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
// acos(cos theta cos phi), in [0, pi]. Computed as the equal
// atan2(horizontal, vertical) of the body z axis in Earth axes, whose
// horizontal part has length sqrt(cos^2 phi sin^2 theta + sin^2 phi):
// unlike acos near 1 it loses nothing at small angles, and with the core's
// own sincos and atan2 (trig.hpp) it gives the same bits on every target.
template <typename Scalar>
Scalar attitude_rad(Scalar theta, Scalar phi) {
  Scalar st = 0, ct = 1, sf = 0, cf = 1;
  trig::sincos(theta, st, ct);
  trig::sincos(phi, sf, cf);
  const Scalar horizontal = std::sqrt(cf * cf * st * st + sf * sf);
  return trig::incidence(horizontal, ct * cf);
}

}  // namespace chutedyn

#endif  // CHUTEDYN_ATTITUDE_HPP
