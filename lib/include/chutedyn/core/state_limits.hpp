// The plausibility limits of a state and of a start time: what init(),
// reset() and set_state() accept beyond being finite. They are far outside
// any flight of a parachute and close enough that a state past them is a
// mistake (degrees given as radians, feet as kilometres, an uninitialised
// variable), not a drop: an absurd but finite state would otherwise run
// and return numbers that mean nothing.
#ifndef CHUTEDYN_CORE_STATE_LIMITS_HPP
#define CHUTEDYN_CORE_STATE_LIMITS_HPP

#include <cmath>
#include <limits>

#include "chutedyn/core/state.hpp"
#include "chutedyn/core/status.hpp"

namespace chutedyn {

inline constexpr double kMaxPosition_m = 1e7;    // |x1|, |y1|, |z1|: Earth's scale
inline constexpr double kMaxVelocity_m_s = 1e4;  // |u|, |v|, |w|: above orbital speed
inline constexpr double kMaxRate_rad_s = 1e3;    // |p|, |q|, |r|: 160 turns a second
inline constexpr double kMaxAngle_rad = 1e6;     // |theta|, |phi|, |psi|: unwrapped angles
// The scalar's spacing at the start time may be at most this part of the
// step: beyond it the time advances unevenly, then not at all.
inline constexpr double kStartTimeResolution = 1.0 / 16.0;

// ok, initial_state_not_finite, or initial_state_implausible (a component
// beyond its limit above).
template <typename Scalar>
Status check_state(const StateVector<Scalar>& y) {
  if (!std::isfinite(y.sum())) return Status::initial_state_not_finite;
  const auto beyond = [&y](int first, double limit) {
    for (int i = first; i < first + 3; ++i)
      if (static_cast<double>(std::abs(y(i))) > limit) return true;
    return false;
  };
  if (beyond(state::u, kMaxVelocity_m_s) || beyond(state::p, kMaxRate_rad_s) ||
      beyond(state::theta, kMaxAngle_rad) || beyond(state::x1, kMaxPosition_m))
    return Status::initial_state_implausible;
  return Status::ok;
}

// ok, initial_state_not_finite, or start_time_too_large: |t0| so large that
// the scalar's spacing there exceeds kStartTimeResolution of the step h.
template <typename Scalar>
Status check_start_time(Scalar t0_s, Scalar step_s) {
  if (!std::isfinite(t0_s)) return Status::initial_state_not_finite;
  const double spacing = static_cast<double>(std::abs(t0_s)) *
                         static_cast<double>(std::numeric_limits<Scalar>::epsilon());
  return spacing <= kStartTimeResolution * static_cast<double>(step_s)
             ? Status::ok
             : Status::start_time_too_large;
}

}  // namespace chutedyn

#endif  // CHUTEDYN_CORE_STATE_LIMITS_HPP
