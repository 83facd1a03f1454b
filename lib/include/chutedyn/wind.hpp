// Wind sources: the air's velocity in Earth axes as a function of time and
// Earth position (the paper's WIND, MODEL.md section 6).
//
// A wind source is any type W with
//   Vector3<S> operator()(S t_s, const Vector3<S>& position_earth_m) const;
// and optionally
//   Status validate() const;                       checked by Simulator::init
//   std::uint32_t begin_step(S t_s, S step_s);     called once before each step
// begin_step lets a source sample a sensor once per step and hold the value
// through the step's evaluations; the step_flag bits it returns are reported
// in the step's flags, and step_flag::wind_discontinuity restarts the
// integration history before the step (so a jump in the wind does not enter
// the Adams polynomials). Sources are held by value and called statically: no
// virtual dispatch in the step.
#ifndef CHUTEDYN_WIND_HPP
#define CHUTEDYN_WIND_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "chutedyn/status.hpp"
#include "chutedyn/types.hpp"
#include "chutedyn/units.hpp"

namespace chutedyn {

template <typename Scalar>
struct StillAir {
  Vector3<Scalar> operator()(Scalar /*t_s*/, const Vector3<Scalar>& /*position*/) const {
    return Vector3<Scalar>::Zero();
  }
};

template <typename Scalar>
struct SteadyWind {
  Vector3<Scalar> velocity_earth_m_s = Vector3<Scalar>::Zero();

  Vector3<Scalar> operator()(Scalar /*t_s*/, const Vector3<Scalar>& /*position*/) const {
    return velocity_earth_m_s;
  }
  Status validate() const {
    return std::isfinite(velocity_earth_m_s.sum()) ? Status::ok : Status::wind_parameter_invalid;
  }
};

// The paper's gust: one half-sine pulse A sin(pi (t - t0) / T) for
// t0 <= t <= t0 + T along a fixed Earth direction, plus an optional steady
// wind. Use make() so the direction is normalised once.
template <typename Scalar>
class HalfSineGust {
 public:
  static HalfSineGust make(Scalar amplitude_m_s, Scalar duration_s, Scalar start_s,
                           const Vector3<Scalar>& direction,
                           const Vector3<Scalar>& steady_m_s = Vector3<Scalar>::Zero()) {
    HalfSineGust g;
    g.amplitude_m_s_ = amplitude_m_s;
    g.duration_s_ = duration_s;
    g.start_s_ = start_s;
    const Scalar n = direction.norm();
    g.unit_direction_ = n > Scalar(0) ? Vector3<Scalar>(direction / n) : Vector3<Scalar>::Zero();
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

 private:
  Scalar amplitude_m_s_ = 0, duration_s_ = 0, start_s_ = 0, omega_rad_s_ = 0;
  Vector3<Scalar> unit_direction_ = Vector3<Scalar>::Zero();
  Vector3<Scalar> steady_m_s_ = Vector3<Scalar>::Zero();
};

namespace detail {
template <class W, class Scalar, class = void>
struct has_begin_step : std::false_type {};
template <class W, class Scalar>
struct has_begin_step<W, Scalar,
                      std::void_t<decltype(std::declval<W&>().begin_step(Scalar(), Scalar()))>>
    : std::true_type {};

template <class W, class = void>
struct has_validate : std::false_type {};
template <class W>
struct has_validate<W, std::void_t<decltype(std::declval<const W&>().validate())>>
    : std::true_type {};
}  // namespace detail

// Calls the optional hooks when the source has them.
template <class Wind, typename Scalar>
std::uint32_t wind_begin_step(Wind& wind, Scalar t_s, Scalar step_s) {
  if constexpr (detail::has_begin_step<Wind, Scalar>::value) {
    return static_cast<std::uint32_t>(wind.begin_step(t_s, step_s));
  } else {
    (void)wind;
    (void)t_s;
    (void)step_s;
    return 0u;
  }
}

template <class Wind>
Status wind_validate(const Wind& wind) {
  if constexpr (detail::has_validate<Wind>::value) {
    return wind.validate();
  } else {
    (void)wind;
    return Status::ok;
  }
}

}  // namespace chutedyn

#endif  // CHUTEDYN_WIND_HPP
