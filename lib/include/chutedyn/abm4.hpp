// Fourth-order Adams-Bashforth-Moulton in PECE mode with RK4 start-up and
// the Milne error estimate (MODEL.md section 5).
//
// The stepper is separate from the system it integrates (as in
// boost.odeint): System is any callable
//   std::uint32_t sys(Scalar t, const Vector& y, Vector& dydt)
// returning step_flag bits. The derivative history lives in a fixed ring
// buffer; nothing is allocated and no history is copied per step.
#ifndef CHUTEDYN_ABM4_HPP
#define CHUTEDYN_ABM4_HPP

#include <array>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "chutedyn/compensated_sum.hpp"
#include "chutedyn/fused.hpp"
#include "chutedyn/numerics.hpp"
#include "chutedyn/rk4.hpp"
#include "chutedyn/status.hpp"

namespace chutedyn {

// MaxHistory: 4 for fixed steps; 7 lets the variable-step mode double the
// step by taking every other point.
template <typename Scalar, int N, int MaxHistory = 4>
class Abm4Stepper {
  static_assert(MaxHistory >= 4, "ABM4 needs four derivatives");

 public:
  using Vector = Eigen::Matrix<Scalar, N, 1>;

  // Unused slots hold zeros, not indeterminate values: snapshots and
  // copies of a fresh stepper are then fully defined.
  Abm4Stepper() {
    for (Vector& v : f_)
      v.setZero();
  }

  // Forgets the history: the next step starts again with RK4.
  void restart() { count_ = 0; }
  int history_size() const { return count_; }
  bool in_startup() const { return count_ < 4; }

  // Evaluates f(t, y) as the first point of a new history.
  template <class System>
  std::uint32_t start(System& sys, Scalar t, const Vector& y) {
    count_ = 0;
    Vector& f0 = slot(1);
    const std::uint32_t flags = sys(t, y, f0);
    if ((flags & step_flag::error_mask) != 0u) return flags;
    advance();
    return flags;
  }

  // One step of size h from (t, y), written to y_next, its compensation
  // (see compensated_sum.hpp) to comp_next and the per-component local
  // error estimate to error_estimate; the inputs are not changed, so the
  // caller commits the step by switching to the outputs (Simulator keeps
  // two buffers and flips between them: no copy per step). The history
  // advances only on success. If any evaluation reports an error bit its
  // flags return, the history is as before (and the outputs are scratch).
  // restart_history starts the step with a new history (RK4), as restart()
  // would, but only once the step succeeds.
  template <class System>
  std::uint32_t do_step(System& sys, Scalar t, Scalar h, const Vector& y,
                        const Vector& compensation, Vector& y_next, Vector& comp_next,
                        Vector& error_estimate, bool restart_history = false) {
    std::uint32_t flags = 0;
    // Until the step commits, the ring is written only in its spare slot
    // (start() puts f(t, y) there); a failure puts head and count back.
    const int saved_head = head_, saved_count = count_;
    const auto fail = [&](std::uint32_t f) {
      head_ = saved_head;
      count_ = saved_count;
      return f;
    };
    if (restart_history) count_ = 0;
    if (count_ == 0) {
      flags |= step_flag::history_restarted | start(sys, t, y);
      if ((flags & step_flag::error_mask) != 0u) return fail(flags);
    }
    const bool startup = count_ < 4;
    Vector k4, startup_f_next;  // start-up only
    Scalar state_sum = 0;       // of y_next: finite if and only if every component is
    Scalar max_error = 0;       // the largest component of error_estimate
    if (startup) {
      // Start-up: classic RK4. Its estimate compares it with the embedded
      // third-order solution y + h/6 (k1 + 2 k2 + 2 k3 + f(y_next)), which
      // costs no evaluation: E = h/6 |k4 - f(y_next)|. It estimates the
      // third-order error, so it over-states RK4's own (it is conservative).
      flags |= step_flag::startup;
      Vector increment;
      flags |= rk4_increment(sys, t, y, f(0), h, increment, k4);
      if ((flags & step_flag::error_mask) != 0u) return fail(flags);
      y_next = y;
      comp_next = compensation;
      compensated_add(y_next, comp_next, increment);
      state_sum = y_next.sum();
    } else {
      const Vector& f0 = f(0);
      const Vector& f1 = f(1);
      const Vector& f2 = f(2);
      const Vector& f3 = f(3);
      // The coefficients scaled by h once per step. Before the evaluation:
      // the predictor's increment and the part of the corrector's that does
      // not depend on the predicted derivative.
      const Scalar h24 = h / Scalar(24);
      const Scalar p0 = Scalar(55) * h24, p1 = Scalar(-59) * h24, p2 = Scalar(37) * h24,
                   p3 = Scalar(-9) * h24;
      const Scalar c_pred = Scalar(9) * h24, c0 = Scalar(19) * h24, c1 = Scalar(-5) * h24;
      // Milne: E = 19/270 |y_corr - y_pred|, taken as the difference of the
      // two increments, (3h/8) times the fourth difference of f (both are
      // small numbers: the estimate is free of the rounding of a large state).
      const Scalar milne = Scalar(19) / Scalar(270);
      Vector y_pred, predictor_increment, corrector_rest, f_pred;
      if constexpr (kWholeVectors) {
        // The same operations in the same order as the loops below (unfused),
        // as whole-vector Eigen expressions: SIMD on the host (3 packets of
        // float, 6 of double).
        predictor_increment = ((p0 * f0 + p1 * f1) + p2 * f2) + p3 * f3;
        y_pred = y + predictor_increment;
        corrector_rest = (c0 * f0 + c1 * f1) + h24 * f2;
        flags |= sys(t + h, y_pred, f_pred);
        if ((flags & step_flag::error_mask) != 0u) return fail(flags);
        const Vector corrector_increment = c_pred * f_pred + corrector_rest;
        const Vector corrected = corrector_increment - compensation;
        y_next = y + corrected;
        comp_next = (y_next - y) - corrected;
        state_sum = y_next.sum();
        error_estimate = (milne * (corrector_increment - predictor_increment)).cwiseAbs();
        max_error = error_estimate.maxCoeff();
      } else {
        // Plain loops over the components: on the Cortex-M (no SIMD) the
        // whole-vector expressions store every temporary and cost 70
        // instructions per step more (M4F float; measured).
        for (int i = 0; i < N; ++i) {
          const Scalar a = f0(i), b = f1(i), c = f2(i), d = f3(i);
          const Scalar increment = mul_add(p3, d, mul_add(p2, c, mul_add(p1, b, p0 * a)));
          predictor_increment(i) = increment;
          y_pred(i) = y(i) + increment;
          corrector_rest(i) = mul_add(h24, c, mul_add(c1, b, c0 * a));
        }
        flags |= sys(t + h, y_pred, f_pred);
        if ((flags & step_flag::error_mask) != 0u) return fail(flags);
        // Correct (compensated sum, see compensated_sum.hpp) and estimate.
        for (int i = 0; i < N; ++i) {
          const Scalar corrector_increment = mul_add(c_pred, f_pred(i), corrector_rest(i));
          const Scalar corrected = corrector_increment - compensation(i);
          const Scalar next = y(i) + corrected;
          comp_next(i) = (next - y(i)) - corrected;
          y_next(i) = next;
          state_sum += next;
          const Scalar error = std::abs(milne * (corrector_increment - predictor_increment(i)));
          error_estimate(i) = error;
          max_error = Numerics<Scalar>::larger(max_error, error);
        }
      }
    }
    // The derivatives were finite, but a state can still overflow (or hold
    // a non-finite component the derivatives do not depend on).
    if (!std::isfinite(state_sum)) return fail(flags | step_flag::state_not_finite);
    // Evaluate at the new state: the newest derivative. It goes straight
    // into the ring's spare slot, except in start-up: after a restart within
    // this step start() has advanced the ring, and the spare is then the old
    // history's oldest entry, which a failure must keep.
    Vector& f_next = startup ? startup_f_next : slot(1);
    flags |= sys(t + h, y_next, f_next);
    if ((flags & step_flag::error_mask) != 0u) return fail(flags);
    // The newest derivative is kept for the steps to come, so it is tested
    // here (the system may leave that out: ModelSystem::check_finite). The
    // step's other derivatives need no test of their own: one that is not
    // finite makes y_next not finite, tested above.
    if (!std::isfinite(f_next.sum())) return fail(flags | step_flag::state_not_finite);
    if (startup) {
      error_estimate = ((h / Scalar(6)) * (k4 - f_next)).cwiseAbs();
      max_error = error_estimate.maxCoeff();
      slot(1) = f_next;
    }
    max_error_ = max_error;
    advance();
    return flags;
  }

  // The same step in place: y, compensation and error_estimate change only
  // on success (copies through temporaries; for callers that keep one
  // state, such as the variable-step driver and the tests).
  template <class System>
  std::uint32_t do_step(System& sys, Scalar t, Scalar h, Vector& y, Vector& compensation,
                        Vector& error_estimate, bool restart_history = false) {
    Vector y_next = Vector::Zero(), comp_next = Vector::Zero(), err = Vector::Zero();
    const std::uint32_t flags =
        do_step(sys, t, h, static_cast<const Vector&>(y), static_cast<const Vector&>(compensation),
                y_next, comp_next, err, restart_history);
    if ((flags & step_flag::error_mask) != 0u) return flags;
    y = y_next;
    compensation = comp_next;
    error_estimate = err;
    return flags;
  }

  // Re-spaces the history from h to h/2 by cubic interpolation of the last
  // four derivatives (fourth-order, like the method). Needs 4 entries.
  bool halve_history() {
    if (count_ < 4) return false;
    const Vector f0 = f(0), f1 = f(1), f2 = f(2), f3 = f(3);
    f(1) = (Scalar(5) * f0 + Scalar(15) * f1 - Scalar(5) * f2 + f3) / Scalar(16);  // t - h/2
    f(2) = f1;                                                                     // t - h
    f(3) = (-f0 + Scalar(9) * f1 + Scalar(9) * f2 - f3) / Scalar(16);              // t - 3h/2
    count_ = 4;
    return true;
  }

  // Re-spaces the history from h to 2h by taking every other point. Needs 7
  // entries (MaxHistory >= 7).
  bool double_history() {
    if (count_ < 7) return false;
    f(1) = f(2);
    f(2) = f(4);
    f(3) = f(6);
    count_ = 4;
    return true;
  }

  // The history for snapshots (snapshot.hpp), newest first, in a canonical
  // form: the count, then MaxHistory derivatives with zeros beyond the
  // count (the ring's position and its spare slot are not state).
  template <class Archive>
  void serialize_state(Archive& a) {
    a.bounded(count_, MaxHistory + 1);
    if constexpr (Archive::loading) head_ = 0;
    for (int back = 0; back < MaxHistory; ++back) {
      Vector v = back < count_ ? f(back) : Vector::Zero();
      a(v);
      if constexpr (Archive::loading) f(back) = v;
    }
  }

  // The largest component of the last successful step's error estimate
  // (kept by the step, found while the loops write it, so that the caller
  // need not search the vector again).
  Scalar max_error_estimate() const { return max_error_; }

  // Newest derivative, f(t_n, y_n); valid when history_size() > 0.
  const Vector& newest_derivative() const { return f(0); }

 private:
  static constexpr int kSlots = MaxHistory + 1;  // one spare for the step in progress
  // Whole-vector expressions where Eigen has SIMD and nothing is fused
  // (fused.hpp: they would not fuse like the loops).
#ifdef EIGEN_VECTORIZE
  static constexpr bool kWholeVectors = !kFusedMultiplyAdd<Scalar>;
#else
  static constexpr bool kWholeVectors = false;
#endif

  // back = 0 is the newest entry; back = -1 (slot(1)) the spare.
  int index(int back) const {
    int i = head_ - back;
    i += (i < 0) ? kSlots : 0;
    i -= (i >= kSlots) ? kSlots : 0;
    return i;
  }
  const Vector& f(int back) const {
    return f_[static_cast<std::size_t>(index(back))];
  }
  Vector& f(int back) {
    return f_[static_cast<std::size_t>(index(back))];
  }
  Vector& slot(int ahead) {
    return f(-ahead);
  }
  void advance() {
    head_ = index(-1);
    count_ += (count_ < MaxHistory) ? 1 : 0;
  }

  std::array<Vector, kSlots> f_{};
  int head_ = 0;
  int count_ = 0;
  Scalar max_error_ = 0;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_ABM4_HPP
