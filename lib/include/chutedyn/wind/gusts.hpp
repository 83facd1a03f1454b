// Discrete gusts along a fixed Earth direction: the paper's half-sine pulse
// (MODEL.md section 6) and the 1-cosine gust of MIL-F-8785C (3.7.4).
//
// Both are functions of time only. The military gust is specified over a
// distance d_m travelled through a frozen air mass; for a vehicle moving at
// V relative to the air that is a rise time d_m / V, which is what these take.
#ifndef CHUTEDYN_GUSTS_HPP
#define CHUTEDYN_GUSTS_HPP

#include <cmath>

#include "chutedyn/core/status.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/math/units.hpp"

namespace chutedyn {

namespace detail {
template <typename Scalar>
Vector3<Scalar> unit_or_zero(const Vector3<Scalar>& v) {
  const Scalar n = v.norm();
  return n > Scalar(0) ? Vector3<Scalar>(v / n) : Vector3<Scalar>::Zero();
}
}  // namespace detail

// A sin(pi (t - t0) / T) for t0 <= t <= t0 + T along a fixed Earth
// direction, plus an optional steady wind. Use make() so the direction is
// normalised once.
template <typename Scalar>
class HalfSineGust {
 public:
  using wind_uniform_in_space = HalfSineGust;  // a function of time alone
  static HalfSineGust make(Scalar amplitude_m_s, Scalar duration_s, Scalar start_s,
                           const Vector3<Scalar>& direction,
                           const Vector3<Scalar>& steady_m_s = Vector3<Scalar>::Zero()) {
    HalfSineGust g;
    g.amplitude_m_s_ = amplitude_m_s;
    g.duration_s_ = duration_s;
    g.start_s_ = start_s;
    g.unit_direction_ = detail::unit_or_zero(direction);
    g.steady_m_s_ = steady_m_s;
    g.omega_rad_s_ = duration_s > Scalar(0) ? kPi<Scalar> / duration_s : Scalar(0);
    return g;
  }

  Status validate() const {
    const bool ok = std::isfinite(amplitude_m_s_) && std::isfinite(start_s_) &&
                    std::isfinite(duration_s_) && duration_s_ > Scalar(0) &&
                    unit_direction_.squaredNorm() > Scalar(0.5) && std::isfinite(steady_m_s_.sum());
    return ok ? Status::ok : Status::wind_parameter_invalid;
  }

  Scalar gust_speed_m_s(Scalar t_s) const {
    const Scalar tau = t_s - start_s_;
    const bool active = tau >= Scalar(0) && tau <= duration_s_;
    // Evaluated whether or not the gust is on, so a step costs the same.
    const Scalar pulse = amplitude_m_s_ * std::sin(omega_rad_s_ * tau);
    return active ? pulse : Scalar(0);
  }

  Vector3<Scalar> operator()(Scalar t_s, const Vector3<Scalar>& /*position*/) const {
    return steady_m_s_ + gust_speed_m_s(t_s) * unit_direction_;
  }

  template <class Archive>
  void configuration(Archive& a) const {
    a(amplitude_m_s_);
    a(duration_s_);
    a(start_s_);
    a(unit_direction_);
    a(steady_m_s_);
  }

 private:
  Scalar amplitude_m_s_ = 0, duration_s_ = 0, start_s_ = 0, omega_rad_s_ = 0;
  Vector3<Scalar> unit_direction_ = Vector3<Scalar>::Zero();
  Vector3<Scalar> steady_m_s_ = Vector3<Scalar>::Zero();
};

// MIL-F-8785C discrete gust: v = (v_m / 2) (1 - cos(pi tau / t_r)) for
// 0 <= tau <= t_r (tau = t - t0), then
//   ramp:  v_m for tau > t_r (the specification's form: the gust stays on),
//   pulse: (v_m / 2) (1 - cos(pi tau / t_r)) until tau = 2 t_r, then 0
//          (the full "1-cosine" bump used for gust-load cases).
// Continuous with a continuous first derivative, so it needs no restart.
enum class GustShape : unsigned char { ramp, pulse };

template <typename Scalar>
class OneMinusCosineGust {
 public:
  using wind_uniform_in_space = OneMinusCosineGust;  // a function of time alone
  static OneMinusCosineGust make(Scalar amplitude_m_s, Scalar rise_time_s, Scalar start_s,
                                 const Vector3<Scalar>& direction,
                                 GustShape shape = GustShape::ramp) {
    OneMinusCosineGust g;
    g.amplitude_m_s_ = amplitude_m_s;
    g.rise_time_s_ = rise_time_s;
    g.start_s_ = start_s;
    g.unit_direction_ = detail::unit_or_zero(direction);
    g.shape_ = shape;
    g.omega_rad_s_ = rise_time_s > Scalar(0) ? kPi<Scalar> / rise_time_s : Scalar(0);
    return g;
  }

  Status validate() const {
    const bool ok = std::isfinite(amplitude_m_s_) && std::isfinite(start_s_) &&
                    std::isfinite(rise_time_s_) && rise_time_s_ > Scalar(0) &&
                    unit_direction_.squaredNorm() > Scalar(0.5);
    return ok ? Status::ok : Status::wind_parameter_invalid;
  }

  Scalar gust_speed_m_s(Scalar t_s) const {
    const Scalar tau = t_s - start_s_;
    const Scalar bump =
        amplitude_m_s_ / Scalar(2) * (Scalar(1) - std::cos(omega_rad_s_ * tau));  // always
    const bool rising = tau >= Scalar(0) && tau <= rise_time_s_;
    const bool after = tau > rise_time_s_;
    if (shape_ == GustShape::ramp) return rising ? bump : (after ? amplitude_m_s_ : Scalar(0));
    const bool on = tau >= Scalar(0) && tau <= Scalar(2) * rise_time_s_;
    return on ? bump : Scalar(0);
  }

  Vector3<Scalar> operator()(Scalar t_s, const Vector3<Scalar>& /*position*/) const {
    return gust_speed_m_s(t_s) * unit_direction_;
  }

  template <class Archive>
  void configuration(Archive& a) const {
    a(amplitude_m_s_);
    a(rise_time_s_);
    a(start_s_);
    a(unit_direction_);
    a(shape_);
  }

 private:
  Scalar amplitude_m_s_ = 0, rise_time_s_ = 0, start_s_ = 0, omega_rad_s_ = 0;
  Vector3<Scalar> unit_direction_ = Vector3<Scalar>::Zero();
  GustShape shape_ = GustShape::ramp;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_GUSTS_HPP
