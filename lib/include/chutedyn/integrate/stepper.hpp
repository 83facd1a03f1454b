// The stepper concept: how the simulator integrates, as a policy
// (Simulator<Scalar, Wind, Attitude, Stepper>). As in boost.odeint, the
// stepper is separate from the system it integrates. A system is any
// callable
//   std::uint32_t sys(Scalar t, const Vector& y, Vector& dydt)
// returning step_flag bits (core/step_flags.hpp); it may take a fourth
// argument, bool check_finite: true asks it to flag state_not_finite when
// its derivative is not finite (it can test the values while they are in
// registers).
//
// A stepper type S<Scalar, N> (Vector = Eigen::Matrix<Scalar, N, 1>) has
//   static constexpr std::uint8_t kId;
//     distinct for each stepper: in the snapshot fingerprint, so that a
//     snapshot restores only into a simulator with the same stepper
//   using Point = StepPoint<Scalar, N>;
//     what the caller keeps of each state: the state, its compensation
//     (detail/compensated_sum.hpp) and what the step's error estimate needs
//   std::uint32_t start(System&, Scalar t, const Vector& y);
//     a new start at (t, y): evaluates f(t, y); on an error bit the stepper
//     is unusable (the simulator starts on a copy and keeps it on success)
//   std::uint32_t step(System&, Scalar t, Scalar h, const Point& from,
//                      Point& to, bool restart_history);
//     one step of size h from `from`, written to `to` (which must not be
//     `from`); on an error bit its flags return and the stepper is as it was
//     before the call (`to` is scratch). restart_history: start again at
//     `from` first (after a discontinuity), as start() would, kept only if
//     the step succeeds
//   Scalar error_estimate(const Point& at, Vector& out) const;
//     the per-component local error estimate of the last successful step,
//     whose result is `at`; returns its largest component (0 before a step)
//   bool in_startup() const;        the next step is a start-up step
//   void restart();                 the next step starts again
//   template <class A> void serialize_state(A&);   for snapshots
// and the tag that names it (Abm4, Rk4) has
//   template <class Scalar, int N> using type = S<Scalar, N>;
#ifndef CHUTEDYN_INTEGRATE_STEPPER_HPP
#define CHUTEDYN_INTEGRATE_STEPPER_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/detail/lane_traits.hpp"

namespace chutedyn {

template <typename Scalar, int N>
struct StepPoint {
  using Vector = Eigen::Matrix<Scalar, N, 1>;
  Vector y = Vector::Zero();
  Vector compensation = Vector::Zero();
  // What the step that made y wrote for its error estimate.
  Vector estimate_basis = Vector::Zero();

  template <class Archive>
  void serialize_state(Archive& a) {
    a(y);
    a(compensation);
    a(estimate_basis);
  }
};

namespace detail {
// Whether a system takes the fourth argument, check_finite.
template <class System, class Scalar, class Vector, class = void>
struct system_checks_finite : std::false_type {};
template <class System, class Scalar, class Vector>
struct system_checks_finite<
    System, Scalar, Vector,
    std::void_t<decltype(std::declval<System&>()(Scalar(0), std::declval<const Vector&>(),
                                                 std::declval<Vector&>(), true))>>
    : std::true_type {};

// f at (t, y), tested for non-finite values: by the system while its
// values are in registers if it takes the request, else here.
template <class System, typename Scalar, class Vector>
std::uint32_t evaluate_checked(System& sys, Scalar t, const Vector& y, Vector& f) {
  if constexpr (system_checks_finite<System, Scalar, Vector>::value) {
    return sys(t, y, f, true);
  } else {
    const std::uint32_t flags = sys(t, y, f);
    return flags | (detail::all_finite(f.sum()) ? 0u : step_flag::state_not_finite);
  }
}
}  // namespace detail

// One step in place, for a caller that keeps one state (tests, the
// variable-step driver): point and error change only on success.
template <class Stepper, class System, typename Scalar, class Point, class Vector>
std::uint32_t step_in_place(Stepper& stepper, System& sys, Scalar t, Scalar h, Point& point,
                            Vector& error, bool restart_history = false) {
  Point next;
  const std::uint32_t flags = stepper.step(sys, t, h, point, next, restart_history);
  if ((flags & step_flag::error_mask) != 0u) return flags;
  point = next;
  (void)stepper.error_estimate(point, error);
  return flags;
}

}  // namespace chutedyn

#endif  // CHUTEDYN_INTEGRATE_STEPPER_HPP
