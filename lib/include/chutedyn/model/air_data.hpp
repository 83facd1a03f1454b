// The air-data stage of the right-hand side (MODEL.md section 4): the wind
// at the canopy centroid C and at the payload, and the velocities of both
// relative to the air, in body axes. For Kirchhoff's equations also the
// rate of change of the wind along C's path (lib/docs/kirchhoff.md).
#ifndef CHUTEDYN_MODEL_AIR_DATA_HPP
#define CHUTEDYN_MODEL_AIR_DATA_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/detail/lane_traits.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/model/kinematics.hpp"
#include "chutedyn/model/parameters.hpp"
#include "chutedyn/wind/source.hpp"
#include "chutedyn/wind/steady.hpp"

namespace chutedyn {

template <typename Scalar>
struct AirData {
  Vector3<Scalar> rel_c;  // C relative to the air, body axes, m/s
  Vector3<Scalar> rel_p;  // the payload at (0, 0, l) relative to the air, body axes, m/s
  // d(wind in body axes)/dt along C's path, m/s^2 (zero unless asked for).
  Vector3<Scalar> wind_rate_body = Vector3<Scalar>::Zero();
};

template <typename Scalar>
class AirDataStage {
 public:
  Status init(const Parameters<Scalar>& p) {
    l_ = p.payload.distance_m;
    return Status::ok;
  }

  // The wind's rate is a central difference over +-interval/2 along the
  // canopy's path: the simulator sets it to the step, so that the
  // evaluations' windows tile the time axis and a wind jump's impulse is
  // kept whole. step_size_invalid (nothing changed) unless finite and > 0.
  Status set_wind_rate_interval(Scalar interval_s) {
    if (!(detail::all_finite(interval_s) && detail::every(interval_s > Scalar(0))))
      return Status::step_size_invalid;
    wind_rate_half_interval_s_ = interval_s / Scalar(2);
    return Status::ok;
  }

  // A wind that is not finite flags step_flag::wind_not_finite (and is
  // taken as zero, so the rejected step stays finite). Still air (a type
  // known at compile time) evaluates and rotates no wind. with_wind_rate:
  // also the wind's rate along the path (Kirchhoff's equations).
  template <class Wind>
  AirData<Scalar> evaluate(Scalar t_s, const BodyFrame<Scalar>& f, const Wind& wind,
                           bool with_wind_rate, std::uint32_t& flags) const {
    AirData<Scalar> a;
    a.rel_c = Vector3<Scalar>(f.U, f.V, f.W);
    a.rel_p = Vector3<Scalar>(f.U + f.Q * l_, f.V - f.P * l_, f.W);
    if constexpr (!std::is_same_v<Wind, StillAir<Scalar>>) {
      const Vector3<Scalar>& pos_c = f.position_m;
      const Vector3<Scalar> pos_p = pos_c + l_ * f.axis_earth();
      Vector3<Scalar> wind_c, wind_p;
      wind_at_two(wind, t_s, pos_c, pos_p, wind_c, wind_p, flags);
      if (!detail::all_finite(wind_c.sum() + wind_p.sum())) {
        flags |= step_flag::wind_not_finite;
        wind_c.setZero();
        wind_p.setZero();
      }
      const Vector3<Scalar> wind_c_body = f.to_body(wind_c);
      a.rel_c -= wind_c_body;
      a.rel_p -= f.to_body(wind_p);
      if (with_wind_rate) {
        // C_be dw/dt - omega x w_b, dw/dt by a central difference along the
        // canopy's Earth velocity.
        const Scalar dt = wind_rate_half_interval_s_;
        const Vector3<Scalar> path = dt * f.earth_velocity();
        const Vector3<Scalar> ahead = wind_at(wind, t_s + dt, Vector3<Scalar>(pos_c + path), flags);
        const Vector3<Scalar> behind =
            wind_at(wind, t_s - dt, Vector3<Scalar>(pos_c - path), flags);
        Vector3<Scalar> rate_earth = (ahead - behind) / (dt + dt);
        if (!detail::all_finite(rate_earth.sum())) {
          flags |= step_flag::wind_not_finite;
          rate_earth.setZero();
        }
        const Vector3<Scalar>& wb = wind_c_body;
        a.wind_rate_body = f.to_body(rate_earth) - Vector3<Scalar>(f.Q * wb.z() - f.R * wb.y(),
                                                                   f.R * wb.x() - f.P * wb.z(),
                                                                   f.P * wb.y() - f.Q * wb.x());
      }
    } else {
      (void)t_s;
      (void)wind;
      (void)with_wind_rate;
    }
    return a;
  }

  Scalar payload_distance_m() const { return l_; }

 private:
  Scalar l_ = 0;
  Scalar wind_rate_half_interval_s_ = Scalar(0.005);
};

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_AIR_DATA_HPP
