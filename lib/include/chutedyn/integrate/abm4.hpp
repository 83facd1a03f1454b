// Fourth-order Adams-Bashforth-Moulton in PECE mode with RK4 start-up and
// the Milne error estimate (MODEL.md section 5), as a stepper policy
// (integrate/stepper.hpp: tag Abm4, the simulator's default).
//
//   predict   y* = y_n + h/24 (55 f_n - 59 f_{n-1} + 37 f_{n-2} - 9 f_{n-3})
//   evaluate  f* = f(t_{n+1}, y*)
//   correct   y_{n+1} = y_n + h/24 (9 f* + 19 f_n - 5 f_{n-1} + f_{n-2})
//   evaluate  f_{n+1} = f(t_{n+1}, y_{n+1})
//
// The first three steps after a (re)start are classic RK4 at the same h.
// The derivative history lives in a fixed ring (integrate/history.hpp);
// nothing is allocated and no history is copied per step.
#ifndef CHUTEDYN_INTEGRATE_ABM4_HPP
#define CHUTEDYN_INTEGRATE_ABM4_HPP

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/detail/compensated_sum.hpp"
#include "chutedyn/detail/fused.hpp"
#include "chutedyn/detail/lane_traits.hpp"
#include "chutedyn/detail/numerics.hpp"
#include "chutedyn/integrate/history.hpp"
#include "chutedyn/integrate/rk4.hpp"
#include "chutedyn/integrate/stepper.hpp"

namespace chutedyn {

// History: 5 for fixed steps (the method reads four derivatives, the last
// step's error estimate a fifth); the variable-step mode keeps 7, so that
// doubling the step can take every other point.
template <typename Scalar, int N, int History = 5>
class Abm4Stepper {
  static_assert(History >= 5, "ABM4 needs four derivatives, its error estimate a fifth");

 public:
  static constexpr std::uint8_t kId = 1;
  using Vector = Eigen::Matrix<Scalar, N, 1>;
  using Point = StepPoint<Scalar, N>;
  using HistoryRing = DerivativeHistory<Scalar, N, History>;

  void restart() {
    history_.clear();
    last_kind_ = kEstimateNone;
  }
  bool in_startup() const { return history_.size() < 4; }
  int history_size() const { return history_.size(); }

  // f(t, y) as the first point of a new history.
  template <class System>
  std::uint32_t start(System& sys, Scalar t, const Vector& y) {
    history_.clear();
    last_kind_ = kEstimateNone;
    const std::uint32_t flags = sys(t, y, history_.spare());
    if ((flags & step_flag::error_mask) != 0u) return flags;
    history_.advance();
    return flags;
  }

  // One step (integrate/stepper.hpp). Until it succeeds, the ring is written
  // only in its spare slot (start() puts f(t, y) there); a failure puts the
  // ring back. The step does not compute its error estimate: it writes to
  // to.estimate_basis the one derivative the estimate needs besides the
  // history (the predicted derivative of a PECE step, RK4's k4 in
  // start-up), and error_estimate() computes it from that when asked.
  template <class System>
  [[gnu::always_inline]] std::uint32_t step(System& sys, Scalar t, Scalar h, const Point& from,
                                            Point& to, bool restart_history = false) {
    std::uint32_t flags = 0;
    const typename HistoryRing::Mark mark = history_.mark();
    const auto fail = [&](std::uint32_t f) {
      history_.rewind(mark);
      return f;
    };
    if (restart_history) history_.clear();
    if (history_.size() == 0) {
      flags |= step_flag::history_restarted | sys(t, from.y, history_.spare());
      if ((flags & step_flag::error_mask) != 0u) return fail(flags);
      history_.advance();
    }
    const bool startup = history_.size() < 4;
    // Start-up only: RK4's k3, then the derivative at the new state.
    Vector startup_f_next;
    Scalar state_sum = 0;  // of to.y: finite if and only if every component is
    if (startup) {
      flags |= step_flag::startup;
      flags |= rk4_increment(
          sys, t, from.y, history_.f(0), h,
          Rk4Scratch<Vector>{to.y, to.compensation, startup_f_next, to.estimate_basis});
      if ((flags & step_flag::error_mask) != 0u) return fail(flags);
      detail::compensated_add_components(from.y, from.compensation, to.compensation, to.y,
                                         to.compensation);
      state_sum = to.y.sum();
    } else {
      const Vector& f0 = history_.f(0);
      const Vector& f1 = history_.f(1);
      const Vector& f2 = history_.f(2);
      const Vector& f3 = history_.f(3);
      // The coefficients scaled by h once per step. Before the evaluation:
      // the predictor's increment and the part of the corrector's that does
      // not depend on the predicted derivative.
      const Coefficients k(h);
      Vector& f_pred = to.estimate_basis;
      // The prediction and the corrector's rest are kept in to.y and
      // to.compensation (scratch until the step succeeds), which the
      // corrector then overwrites component by component after reading.
      Vector& y_p = to.y;
      Vector& rest = to.compensation;
      if constexpr (kWholeVectors) {
        // Whole-vector Eigen expressions (SIMD on the host), the same
        // operations in the same order as the loops below (component-wise:
        // the aliasing is safe).
        y_p = from.y + predictor_increment(k, f0, f1, f2, f3);
        rest = corrector_part(k, f0, f1, f2);
        flags |= sys(t + h, y_p, f_pred);
        if ((flags & step_flag::error_mask) != 0u) return fail(flags);
        rest = corrector_increment(k, f_pred, rest);
        detail::compensated_add<Vector>(from.y, from.compensation, rest, to.y, to.compensation);
        state_sum = to.y.sum();
      } else {
        // Plain loops over the components (no SIMD: whole-vector expressions
        // would store every temporary).
#pragma GCC unroll 12
        for (int i = 0; i < N; ++i) {
          const Scalar a = f0(i), b = f1(i), c = f2(i), d = f3(i);
          y_p(i) = from.y(i) + predictor_increment(k, a, b, c, d);
          rest(i) = corrector_part(k, a, b, c);
        }
        flags |= sys(t + h, y_p, f_pred);
        if ((flags & step_flag::error_mask) != 0u) return fail(flags);
#pragma GCC unroll 12
        for (int i = 0; i < N; ++i) {
          Scalar next, comp_next;
          detail::compensated_add<Scalar>(from.y(i), from.compensation(i),
                                          corrector_increment(k, f_pred(i), rest(i)), next,
                                          comp_next);
          to.compensation(i) = comp_next;
          to.y(i) = next;
          state_sum += next;
        }
      }
    }
    // The derivatives were finite, but a state can still overflow (or hold
    // a non-finite component the derivatives do not depend on).
    if (!detail::all_finite(state_sum)) return fail(flags | step_flag::state_not_finite);
    // The newest derivative, at the new state, kept for the steps to come
    // and so tested for non-finite values (the step's other derivatives need
    // no test: one that is not finite makes the state not finite). It goes
    // straight into the ring's spare slot, except in start-up: after a
    // restart within this step the spare is the old history's oldest
    // entry, which a failure must keep.
    Vector& f_next = startup ? startup_f_next : history_.spare();
    flags |= detail::evaluate_checked(sys, t + h, to.y, f_next);
    if ((flags & step_flag::error_mask) != 0u) return fail(flags);
    if (startup) history_.spare() = f_next;
    history_.advance();
    last_h_ = h;
    last_kind_ = startup ? kEstimateStartup : kEstimateAdams;
    return flags;
  }

  // The per-component local error estimate of the last successful step,
  // whose result is `at`; returns its largest component. The rest comes
  // from the history, so the estimate is valid until the history changes
  // (the next successful step, a restart); a failed step does not change
  // it. Zero before the first step of a history.
  //
  // PECE (Milne): E = 19/270 |y_corr - y_pred|, as the difference of the
  // corrector's and the predictor's increments (both small numbers: free of
  // the rounding of a large state), the operations of the step's own sums.
  // Start-up: RK4 against the embedded third-order solution
  // y + h/6 (k1 + 2 k2 + 2 k3 + f(y_next)), E = h/6 |k4 - f(y_next)|; it
  // estimates the third-order error, so it over-states RK4's own.
  Scalar error_estimate(const Point& at, Vector& out) const {
    const Vector& basis = at.estimate_basis;
    Scalar largest = 0;
    if (last_kind_ == kEstimateStartup) {
      out = ((last_h_ / Scalar(6)) * (basis - history_.f(0))).cwiseAbs();
      return out.maxCoeff();
    }
    if (last_kind_ != kEstimateAdams || history_.size() < 5) {
      out.setZero();
      return largest;
    }
    // The step's f0..f3 are now one further back.
    const Coefficients k(last_h_);
    const Scalar milne = Scalar(19) / Scalar(270);
    const Vector& f0 = history_.f(1);
    const Vector& f1 = history_.f(2);
    const Vector& f2 = history_.f(3);
    const Vector& f3 = history_.f(4);
    for (int i = 0; i < N; ++i) {
      const Scalar a = f0(i), b = f1(i), c = f2(i), d = f3(i);
      const Scalar corrector = corrector_increment(k, basis(i), corrector_part(k, a, b, c));
      const Scalar error = std::abs(milne * (corrector - predictor_increment(k, a, b, c, d)));
      out(i) = error;
      largest = Numerics<Scalar>::larger(largest, error);
    }
    return largest;
  }

  // The history, then what error_estimate() needs besides the point: the
  // kind of the last step and its size.
  template <class Archive>
  void serialize_state(Archive& a) {
    history_.serialize_state(a);
    a.bounded(last_kind_, kEstimateKinds);
    a(last_h_);
  }

  // For a driver that re-spaces the history (the variable-step mode,
  // analysis/variable_step.hpp); forget_estimate() then, since the last
  // step's estimate no longer matches it.
  HistoryRing& history() {
    return history_;
  }
  const HistoryRing& history() const {
    return history_;
  }
  void forget_estimate() {
    last_kind_ = kEstimateNone;
  }

 private:
  // What the last successful step was, for error_estimate().
  static constexpr int kEstimateNone = 0, kEstimateStartup = 1, kEstimateAdams = 2,
                       kEstimateKinds = 3;

  // The method's coefficients scaled by h.
  struct Coefficients {
    explicit Coefficients(Scalar h)
        : h24(h / Scalar(24)),
          p0(Scalar(55) * h24),
          p1(Scalar(-59) * h24),
          p2(Scalar(37) * h24),
          p3(Scalar(-9) * h24),
          c_pred(Scalar(9) * h24),
          c0(Scalar(19) * h24),
          c1(Scalar(-5) * h24) {}
    Scalar h24, p0, p1, p2, p3, c_pred, c0, c1;
  };
  // The predictor's increment, the corrector's part without the predicted
  // derivative, and the corrector's increment, each one component (T the
  // scalar) or a whole vector (T an Eigen expression, unfused only): the
  // step, its vector form and the estimate share them, so all three do the
  // same arithmetic.
  template <class T>
  static auto predictor_increment(const Coefficients& k, const T& a, const T& b, const T& c,
                                  const T& d) {
    return detail::mul_add_any(
        k.p3, d, detail::mul_add_any(k.p2, c, detail::mul_add_any(k.p1, b, k.p0 * a)));
  }
  template <class T>
  static auto corrector_part(const Coefficients& k, const T& a, const T& b, const T& c) {
    return detail::mul_add_any(k.h24, c, detail::mul_add_any(k.c1, b, k.c0 * a));
  }
  template <class T, class U>
  static auto corrector_increment(const Coefficients& k, const T& f_pred, const U& rest) {
    return detail::mul_add_any(k.c_pred, f_pred, rest);
  }

  // Whole-vector expressions where Eigen has SIMD and nothing is fused
  // (detail/fused.hpp: they would not fuse like the loops).
#ifdef EIGEN_VECTORIZE
  static constexpr bool kWholeVectors = !kFusedMultiplyAdd<Scalar>;
#else
  static constexpr bool kWholeVectors = false;
#endif

  HistoryRing history_{};
  int last_kind_ = kEstimateNone;
  Scalar last_h_ = 0;
};

// The tag of the policy.
struct Abm4 {
  template <class Scalar, int N>
  using type = Abm4Stepper<Scalar, N>;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_INTEGRATE_ABM4_HPP
