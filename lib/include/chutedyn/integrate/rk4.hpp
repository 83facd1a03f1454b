// Classic fourth-order Runge-Kutta, used to start the Adams history and
// available on its own.
#ifndef CHUTEDYN_RK4_HPP
#define CHUTEDYN_RK4_HPP

#include <cstdint>

#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"

namespace chutedyn {

// System: std::uint32_t sys(Scalar t, const Vector& y, Vector& dydt), which
// returns step_flag bits. Given k1 = f(t, y), computes the RK4 increment
// h/6 (k1 + 2 k2 + 2 k3 + k4) and k4. Stops at the first evaluation with an
// error bit and returns its flags.
template <class System, class Vector, typename Scalar>
std::uint32_t rk4_increment(System& sys, Scalar t, const Vector& y, const Vector& k1, Scalar h,
                            Vector& increment, Vector& k4) {
  const Scalar half = h / Scalar(2);
  Vector k2, k3, stage;
  stage = y + half * k1;
  std::uint32_t flags = sys(t + half, stage, k2);
  if ((flags & step_flag::error_mask) != 0u) return flags;
  stage = y + half * k2;
  flags |= sys(t + half, stage, k3);
  if ((flags & step_flag::error_mask) != 0u) return flags;
  stage = y + h * k3;
  flags |= sys(t + h, stage, k4);
  if ((flags & step_flag::error_mask) != 0u) return flags;
  increment = (h / Scalar(6)) * (k1 + Scalar(2) * (k2 + k3) + k4);
  return flags;
}

// A plain RK4 step (four evaluations): y <- y(t + h). The state is left
// unchanged when an evaluation reports an error bit.
template <class System, class Vector, typename Scalar>
std::uint32_t rk4_step(System& sys, Scalar t, Scalar h, Vector& y) {
  Vector k1, k4, increment;
  std::uint32_t flags = sys(t, y, k1);
  if ((flags & step_flag::error_mask) != 0u) return flags;
  flags |= rk4_increment(sys, t, y, k1, h, increment, k4);
  if ((flags & step_flag::error_mask) != 0u) return flags;
  y += increment;
  return flags;
}

}  // namespace chutedyn

#endif  // CHUTEDYN_RK4_HPP
