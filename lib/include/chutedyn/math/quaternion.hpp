// The unit quaternion of the body-to-Earth rotation (lib/docs/quaternion.md):
// its direction cosines, its rates, and the conversions to and from the
// paper's 3-2-1 Euler angles.
#ifndef CHUTEDYN_MATH_QUATERNION_HPP
#define CHUTEDYN_MATH_QUATERNION_HPP

#include <cmath>

#include "chutedyn/math/trig.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/math/units.hpp"

namespace chutedyn {

template <typename Scalar>
using Quaternion = Eigen::Matrix<Scalar, 4, 1>;  // (q0, q1, q2, q3), q0 the scalar part

// C_eb of a quaternion by its entries (row-major, c[3 * row + col]),
// divided by |q|^2 so that an un-normalised quaternion (between
// renormalisations, or in a stage of a step) still gives a rotation.
template <typename Scalar>
void quaternion_to_dcm(Scalar q0, Scalar q1, Scalar q2, Scalar q3, Scalar c[9]) {
  const Scalar s = Scalar(1) / (((q0 * q0 + q1 * q1) + q2 * q2) + q3 * q3);
  const Scalar two_s = s + s;
  c[0] = ((q0 * q0 + q1 * q1) - (q2 * q2 + q3 * q3)) * s;
  c[1] = (q1 * q2 - q0 * q3) * two_s;
  c[2] = (q1 * q3 + q0 * q2) * two_s;
  c[3] = (q1 * q2 + q0 * q3) * two_s;
  c[4] = ((q0 * q0 + q2 * q2) - (q1 * q1 + q3 * q3)) * s;
  c[5] = (q2 * q3 - q0 * q1) * two_s;
  c[6] = (q1 * q3 - q0 * q2) * two_s;
  c[7] = (q2 * q3 + q0 * q1) * two_s;
  c[8] = ((q0 * q0 + q3 * q3) - (q1 * q1 + q2 * q2)) * s;
}

// The quaternion of the 3-2-1 angles (psi about z, then theta about y, then
// phi about x), with q0 >= 0.
template <typename Scalar>
Quaternion<Scalar> quaternion_from_euler(Scalar theta, Scalar phi, Scalar psi) {
  Scalar st, ct, sf, cf, sp, cp;
  trig::sincos(theta / Scalar(2), st, ct);
  trig::sincos(phi / Scalar(2), sf, cf);
  trig::sincos(psi / Scalar(2), sp, cp);
  Quaternion<Scalar> q(cf * ct * cp + sf * st * sp, sf * ct * cp - cf * st * sp,
                       cf * st * cp + sf * ct * sp, cf * ct * sp - sf * st * cp);
  if (q(0) < Scalar(0)) q = -q;
  return q;
}

namespace detail {
// atan2(y, x) from the core's incidence (trig.hpp), in (-pi, pi].
template <typename Scalar>
Scalar atan2_full(Scalar y, Scalar x) {
  return std::copysign(trig::incidence(std::abs(y), x), y);
}
// x - 2 pi k nearest to reference.
template <typename Scalar>
Scalar unwrap_near(Scalar x, Scalar reference) {
  const Scalar turn = Scalar(2) * kPi<Scalar>;
  return x + turn * std::round((reference - x) / turn);
}
}  // namespace detail

// The 3-2-1 angles of a quaternion. theta in [-pi/2, pi/2]; phi and psi
// are taken within half a turn of previous_phi and previous_psi, so a
// continuous motion gives continuous angles, as the Euler form's
// integrated angles are (through theta = +-90 deg they jump by half a
// turn: the 3-2-1 angles of that attitude do).
//
// Near theta = +-90 deg phi and psi are each ill-conditioned (only
// phi -+ psi is defined at the singularity), but the rotation they give
// must still be the quaternion's: psi comes from (c00, c10), whose errors
// enter the rotation multiplied by cos theta, and there (|sin theta| >
// 1/sqrt 2) phi is solved from c01 and c11 given that psi, which those
// two entries then reproduce. At theta = +-90 deg exactly psi keeps
// previous_psi.
template <typename Scalar>
void euler_from_quaternion(const Quaternion<Scalar>& q, Scalar previous_phi, Scalar previous_psi,
                           Scalar& theta, Scalar& phi, Scalar& psi) {
  Scalar c[9];
  quaternion_to_dcm(q(0), q(1), q(2), q(3), c);
  const Scalar horizontal = std::sqrt(c[0] * c[0] + c[3] * c[3]);  // cos theta
  const Scalar st = -c[6];                                         // sin theta
  theta = detail::atan2_full(st, horizontal);
  psi = horizontal > Scalar(0) ? detail::unwrap_near(detail::atan2_full(c[3], c[0]), previous_psi)
                               : previous_psi;
  Scalar sf = c[7], cf = c[8];  // sin phi cos theta, cos phi cos theta
  if (std::abs(st) > Scalar(0.7071067811865476)) {
    // c01 = sf st cp - cf sp, c11 = sf st sp + cf cp, solved for (sf, cf).
    Scalar sp, cp;
    trig::sincos(psi, sp, cp);
    sf = (cp * c[1] + sp * c[4]) / st;
    cf = cp * c[4] - sp * c[1];
  }
  phi = detail::unwrap_near(detail::atan2_full(sf, cf), previous_phi);
}

// dq/dt = q (x) (0, omega) / 2, omega the body rates (P, Q, R).
template <typename Scalar>
void quaternion_rates(Scalar q0, Scalar q1, Scalar q2, Scalar q3, Scalar P, Scalar Q, Scalar R,
                      Scalar out[4]) {
  const Scalar h(0.5);
  out[0] = -h * ((q1 * P + q2 * Q) + q3 * R);
  out[1] = h * ((q0 * P + q2 * R) - q3 * Q);
  out[2] = h * ((q0 * Q + q3 * P) - q1 * R);
  out[3] = h * ((q0 * R + q1 * Q) - q2 * P);
}

}  // namespace chutedyn

#endif  // CHUTEDYN_MATH_QUATERNION_HPP
