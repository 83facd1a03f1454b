// The unsteady damping moment of the canopy (canopy.pitch_damping, C_mq;
// lib/docs/identification.md), as a compile-time policy of the model
// (model/options.hpp):
//   NoPitchDamping         the paper's model: nothing computed; init refuses
//                          a C_mq other than 0 (pitch_damping_not_in_model)
//   PitchDamping           the moment q_c S0 D0 C_mq (D0 / 2 V_c) (p, q, 0)
//                          about C in every evaluation
//   SelectablePitchDamping the same, computed only when C_mq is not 0 (a
//                          run-time branch per evaluation)
// With the canopy's air velocity v_c (V_c = |v_c|) and rho S0 / 2 the
// moment is (rho S0 / 2) V_c (C_mq D0^2 / 2) (p, q, 0).
#ifndef CHUTEDYN_MODEL_PITCH_DAMPING_HPP
#define CHUTEDYN_MODEL_PITCH_DAMPING_HPP

#include <cmath>

#include "chutedyn/core/status.hpp"
#include "chutedyn/detail/fused.hpp"
#include "chutedyn/detail/lane_traits.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/model/parameters.hpp"

namespace chutedyn {

template <typename Scalar>
class NoPitchDamping {
 public:
  // Parameters validated first (a C_mq not finite is refused by them).
  [[nodiscard]] Status init(const Parameters<Scalar>& p) const {
    return detail::every(p.canopy.pitch_damping == Scalar(0)) ? Status::ok
                                                              : Status::pitch_damping_not_in_model;
  }
  void add_to(const Vector3<Scalar>& /*air_c*/, Scalar /*half_rho_s0*/, Scalar /*p*/, Scalar /*q*/,
              Vector3<Scalar>& /*moment_n_m*/) const {}
};

template <typename Scalar>
class PitchDamping {
 public:
  [[nodiscard]] Status init(const Parameters<Scalar>& p) {
    const Scalar d0 = p.canopy.nominal_diameter_m;
    damping_ = p.canopy.pitch_damping * d0 * d0 / Scalar(2);
    return Status::ok;
  }
  // Adds the moment about C (body axes, N m) at the canopy's air velocity
  // air_c (m/s), rho S0 / 2 (kg/m) and the rates p, q (rad/s).
  void add_to(const Vector3<Scalar>& air_c, Scalar half_rho_s0, Scalar p, Scalar q,
              Vector3<Scalar>& moment_n_m) const {
    const Vector3<Scalar>& v = air_c;
    const Scalar speed = std::sqrt(mul_add(v.z(), v.z(), mul_add(v.x(), v.x(), v.y() * v.y())));
    const Scalar k = half_rho_s0 * speed * damping_;
    moment_n_m.x() = mul_add(k, p, moment_n_m.x());
    moment_n_m.y() = mul_add(k, q, moment_n_m.y());
  }

 protected:
  Scalar damping_ = 0;  // C_mq D0^2 / 2, m^2
};

template <typename Scalar>
class SelectablePitchDamping : public PitchDamping<Scalar> {
 public:
  void add_to(const Vector3<Scalar>& air_c, Scalar half_rho_s0, Scalar p, Scalar q,
              Vector3<Scalar>& moment_n_m) const {
    if (this->damping_ != Scalar(0))
      PitchDamping<Scalar>::add_to(air_c, half_rho_s0, p, q, moment_n_m);
  }
};

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_PITCH_DAMPING_HPP
