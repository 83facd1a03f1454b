// The simplest wind sources: still air and a steady wind.
#ifndef CHUTEDYN_WIND_STEADY_HPP
#define CHUTEDYN_WIND_STEADY_HPP

#include <cmath>

#include "chutedyn/core/status.hpp"
#include "chutedyn/math/types.hpp"

namespace chutedyn {

// No wind. A simulator with StillAir evaluates no wind at all (the model
// knows the type at compile time).
template <typename Scalar>
struct StillAir {
  Vector3<Scalar> operator()(Scalar /*t_s*/, const Vector3<Scalar>& /*position*/) const {
    return Vector3<Scalar>::Zero();
  }
};

// The same air velocity everywhere and always (Earth axes, m/s).
template <typename Scalar>
struct SteadyWind {
  using wind_uniform_in_space = SteadyWind;  // a function of time alone
  Vector3<Scalar> velocity_earth_m_s = Vector3<Scalar>::Zero();

  Vector3<Scalar> operator()(Scalar /*t_s*/, const Vector3<Scalar>& /*position*/) const {
    return velocity_earth_m_s;
  }
  [[nodiscard]] Status validate() const {
    return std::isfinite(velocity_earth_m_s.sum()) ? Status::ok : Status::wind_parameter_invalid;
  }
  template <class Archive>
  void configuration(Archive& a) const {
    a(velocity_earth_m_s);
  }
};

}  // namespace chutedyn

#endif  // CHUTEDYN_WIND_STEADY_HPP
