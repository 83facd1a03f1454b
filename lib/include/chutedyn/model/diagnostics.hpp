// What one evaluation of the right-hand side found besides the
// derivatives: only what it computes anyway is stored; speeds and the
// payload's incidence are derived on request, so no evaluation pays for
// outputs nobody reads.
#ifndef CHUTEDYN_MODEL_DIAGNOSTICS_HPP
#define CHUTEDYN_MODEL_DIAGNOSTICS_HPP

#include <cmath>

#include "chutedyn/math/trig.hpp"
#include "chutedyn/math/types.hpp"

namespace chutedyn {

template <typename Scalar>
struct Diagnostics {
  Scalar alpha_c_rad = 0;  // incidence at the canopy, [0, pi]
  Scalar cos_theta = 1;    // cos of the Euler pitch angle (1 in the quaternion form)
  Vector3<Scalar> air_velocity_c_body_m_s = Vector3<Scalar>::Zero();  // C relative to the air
  Vector3<Scalar> air_velocity_p_body_m_s = Vector3<Scalar>::Zero();  // payload, ditto
  Vector3<Scalar> force_body_n = Vector3<Scalar>::Zero();             // (X, Y, Z)
  Vector3<Scalar> moment_body_n_m = Vector3<Scalar>::Zero();          // (L, M, N) about C

  Scalar airspeed_c_m_s() const { return air_velocity_c_body_m_s.norm(); }
  Scalar airspeed_p_m_s() const { return air_velocity_p_body_m_s.norm(); }
  // Incidence at the payload, [0, pi], defined as at the canopy.
  Scalar alpha_p_rad() const {
    const Vector3<Scalar>& v = air_velocity_p_body_m_s;
    return trig::incidence(std::sqrt(v.x() * v.x() + v.y() * v.y()), v.z());
  }
};

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_DIAGNOSTICS_HPP
