// Classic fourth-order Runge-Kutta: the increment (which the ABM4 stepper's
// start-up uses) and a fixed-step stepper policy of its own (tag Rk4,
// integrate/stepper.hpp).
#ifndef CHUTEDYN_INTEGRATE_RK4_HPP
#define CHUTEDYN_INTEGRATE_RK4_HPP

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/detail/compensated_sum.hpp"
#include "chutedyn/detail/lane_traits.hpp"
#include "chutedyn/integrate/history.hpp"
#include "chutedyn/integrate/stepper.hpp"

namespace chutedyn {

// The storage of an RK4 increment, the caller's: four distinct vectors,
// none of them the state or k1 (a stepper lends its result point's, which
// is scratch until the step succeeds, so a step needs no vector of its own
// for the stages).
template <class Vector>
struct Rk4Scratch {
  Vector& stage;      // the stages' states
  Vector& increment;  // k2, then k2 + k3, then the increment
  Vector& k3;
  Vector& k4;
};

// Given k1 = f(t, y): s.increment = h/6 (k1 + 2 (k2 + k3) + k4) and s.k4.
// Stops at the first evaluation with an error bit and returns its flags
// (the scratch then holds partial results).
template <class System, class Vector, typename Scalar>
[[gnu::always_inline]] inline std::uint32_t rk4_increment(System& sys, Scalar t, const Vector& y,
                                                          const Vector& k1, Scalar h,
                                                          const Rk4Scratch<Vector>& s) {
  const Scalar half = h / Scalar(2);
  s.stage = y + half * k1;
  std::uint32_t flags = sys(t + half, s.stage, s.increment);
  if ((flags & step_flag::error_mask) != 0u) return flags;
  s.stage = y + half * s.increment;
  flags |= sys(t + half, s.stage, s.k3);
  if ((flags & step_flag::error_mask) != 0u) return flags;
  s.stage = y + h * s.k3;
  s.increment += s.k3;  // k2 + k3 (component-wise: aliasing is safe)
  flags |= sys(t + h, s.stage, s.k4);
  if ((flags & step_flag::error_mask) != 0u) return flags;
  s.increment = (h / Scalar(6)) * (k1 + Scalar(2) * s.increment + s.k4);
  return flags;
}

// A plain RK4 step (four evaluations): y <- y(t + h); y is unchanged when
// an evaluation reports an error bit.
template <class System, class Vector, typename Scalar>
std::uint32_t rk4_step(System& sys, Scalar t, Scalar h, Vector& y) {
  Vector k1, stage, increment, k3, k4;
  std::uint32_t flags = sys(t, y, k1);
  if ((flags & step_flag::error_mask) != 0u) return flags;
  flags |= rk4_increment(sys, t, y, k1, h, Rk4Scratch<Vector>{stage, increment, k3, k4});
  if ((flags & step_flag::error_mask) != 0u) return flags;
  y += increment;
  return flags;
}

// Fixed-step RK4 as a stepper policy: four evaluations per step, the last
// at the new state (which the next step takes as its k1, so the caller's
// diagnostics are those of the state reached). Fourth order like ABM4 but
// with no start-up and no history to restart: a step after a discontinuity
// costs the same as any other. Its estimate is the start-up's of ABM4,
// h/6 |k4 - f(y_next)| (the embedded third-order solution).
template <typename Scalar, int N>
class Rk4Stepper {
 public:
  static constexpr std::uint8_t kId = 2;
  using Vector = Eigen::Matrix<Scalar, N, 1>;
  using Point = StepPoint<Scalar, N>;

  void restart() {
    newest_.clear();
    estimated_ = false;
  }
  bool in_startup() const { return false; }

  template <class System>
  std::uint32_t start(System& sys, Scalar t, const Vector& y) {
    restart();
    const std::uint32_t flags = sys(t, y, newest_.spare());
    if ((flags & step_flag::error_mask) != 0u) return flags;
    newest_.advance();
    return flags;
  }

  template <class System>
  std::uint32_t step(System& sys, Scalar t, Scalar h, const Point& from, Point& to,
                     bool restart_history = false) {
    std::uint32_t flags = 0;
    const typename Ring::Mark mark = newest_.mark();
    const auto fail = [&](std::uint32_t f) {
      newest_.rewind(mark);
      return f;
    };
    if (restart_history || newest_.size() == 0) {
      // k1 again at the start (a wind that jumped gives another one).
      newest_.clear();
      flags |= step_flag::history_restarted | sys(t, from.y, newest_.spare());
      if ((flags & step_flag::error_mask) != 0u) return fail(flags);
      newest_.advance();
    }
    // RK4's k3, then the derivative at the new state if the history
    // restarted in this step: the spare slot then holds the old history's
    // newest entry, which a failure must keep.
    Vector k3;
    flags |= rk4_increment(sys, t, from.y, newest_.f(0), h,
                           Rk4Scratch<Vector>{to.y, to.compensation, k3, to.estimate_basis});
    if ((flags & step_flag::error_mask) != 0u) return fail(flags);
    detail::compensated_add_components(from.y, from.compensation, to.compensation, to.y,
                                       to.compensation);
    if (!detail::all_finite(to.y.sum())) return fail(flags | step_flag::state_not_finite);
    const bool restarted = (flags & step_flag::history_restarted) != 0u;
    Vector& f_next = restarted ? k3 : newest_.spare();
    flags |= detail::evaluate_checked(sys, t + h, to.y, f_next);
    if ((flags & step_flag::error_mask) != 0u) return fail(flags);
    if (restarted) newest_.spare() = f_next;
    newest_.advance();
    last_h_ = h;
    estimated_ = true;
    return flags;
  }

  Scalar error_estimate(const Point& at, Vector& out) const {
    if (!estimated_) {
      out.setZero();
      return Scalar(0);
    }
    out = ((last_h_ / Scalar(6)) * (at.estimate_basis - newest_.f(0))).cwiseAbs();
    return out.maxCoeff();
  }

  template <class Archive>
  void serialize_state(Archive& a) {
    newest_.serialize_state(a);
    a(estimated_);
    a(last_h_);
  }

 private:
  // The derivative at the current state, and a spare for the step.
  using Ring = DerivativeHistory<Scalar, N, 1>;
  Ring newest_{};
  bool estimated_ = false;
  Scalar last_h_ = 0;
};

struct Rk4 {
  template <class Scalar, int N>
  using type = Rk4Stepper<Scalar, N>;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_INTEGRATE_RK4_HPP
