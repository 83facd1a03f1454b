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

  // One step of size h from (t, y). On success y and its compensation
  // (see compensated_sum.hpp) move to t + h, error_estimate receives the
  // per-component local error estimate and the history advances. If any
  // evaluation reports an error bit nothing changes (the history included)
  // and its flags return. restart_history starts the step with a new
  // history (RK4), as restart() would, but only once the step succeeds.
  template <class System>
  std::uint32_t do_step(System& sys, Scalar t, Scalar h, Vector& y, Vector& compensation,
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
    Vector y_next, comp_next;
    Vector f_next;  // committed to the ring's spare slot with the step
    Vector err;
    if (count_ < 4) {
      // Start-up: classic RK4. Its estimate compares it with the embedded
      // third-order solution y + h/6 (k1 + 2 k2 + 2 k3 + f(y_next)), which
      // costs no evaluation: E = h/6 |k4 - f(y_next)|. It estimates the
      // third-order error, so it over-states RK4's own (it is conservative).
      flags |= step_flag::startup;
      Vector increment, k4;
      flags |= rk4_increment(sys, t, y, f(0), h, increment, k4);
      if ((flags & step_flag::error_mask) != 0u) return fail(flags);
      y_next = y;
      comp_next = compensation;
      compensated_add(y_next, comp_next, increment);
      flags |= sys(t + h, y_next, f_next);
      if ((flags & step_flag::error_mask) != 0u) return fail(flags);
      err = ((h / Scalar(6)) * (k4 - f_next)).cwiseAbs();
    } else {
      const Vector& f0 = f(0);
      const Vector& f1 = f(1);
      const Vector& f2 = f(2);
      const Vector& f3 = f(3);
      // The coefficients scaled by h once per step; one pass over the
      // history gives the predictor and the parts of the corrector and of
      // the Milne estimate that do not depend on the predicted derivative,
      // so the history is read once.
      const Scalar h24 = h / Scalar(24);
      const Scalar p0 = Scalar(55) * h24, p1 = Scalar(-59) * h24, p2 = Scalar(37) * h24,
                   p3 = Scalar(-9) * h24;
      const Scalar c_pred = Scalar(9) * h24, c0 = Scalar(19) * h24, c1 = Scalar(-5) * h24;
      Vector y_pred, corrector_rest, milne_rest;
      for (int i = 0; i < N; ++i) {
        const Scalar a = f0(i), b = f1(i), c = f2(i), d = f3(i);
        y_pred(i) = y(i) + (((p0 * a + p1 * b) + p2 * c) + p3 * d);
        corrector_rest(i) = (c0 * a + c1 * b) + h24 * c;
        milne_rest(i) = ((Scalar(-4) * a + Scalar(6) * b) + Scalar(-4) * c) + d;
      }
      // Evaluate at the prediction.
      Vector f_pred;
      flags |= sys(t + h, y_pred, f_pred);
      if ((flags & step_flag::error_mask) != 0u) return fail(flags);
      // Correct (compensated sum, see compensated_sum.hpp) and estimate.
      // Milne: E = 19/270 |y_corr - y_pred|. The difference of the two
      // increments is (3h/8) times the fourth difference of f, so
      // E = (19/720) h |f* - 4 f_n + 6 f_n-1 - 4 f_n-2 + f_n-3|, computed
      // from the derivatives, free of the rounding of a large state.
      const Scalar milne = Scalar(19) / Scalar(720) * h;
      for (int i = 0; i < N; ++i) {
        const Scalar corrected = (c_pred * f_pred(i) + corrector_rest(i)) - compensation(i);
        const Scalar next = y(i) + corrected;
        comp_next(i) = (next - y(i)) - corrected;
        y_next(i) = next;
        err(i) = std::abs(milne * (f_pred(i) + milne_rest(i)));
      }
      // Evaluate at the corrected state: the newest derivative.
      flags |= sys(t + h, y_next, f_next);
      if ((flags & step_flag::error_mask) != 0u) return fail(flags);
    }
    // The derivatives were finite, but a state can still overflow (or hold
    // a non-finite component the derivatives do not depend on).
    if (!std::isfinite(y_next.sum())) return fail(flags | step_flag::state_not_finite);
    y = y_next;
    compensation = comp_next;
    error_estimate = err;
    slot(1) = f_next;
    advance();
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

  // Newest derivative, f(t_n, y_n); valid when history_size() > 0.
  const Vector& newest_derivative() const { return f(0); }

 private:
  static constexpr int kSlots = MaxHistory + 1;  // one spare for the step in progress

  // back = 0 is the newest entry; back = -1 (slot(1)) the spare.
  int index(int back) const {
    int i = head_ - back;
    i += (i < 0) ? kSlots : 0;
    i -= (i >= kSlots) ? kSlots : 0;
    return i;
  }
  const Vector& f(int back) const { return f_[static_cast<std::size_t>(index(back))]; }
  Vector& f(int back) { return f_[static_cast<std::size_t>(index(back))]; }
  Vector& slot(int ahead) { return f(-ahead); }
  void advance() {
    head_ = index(-1);
    count_ += (count_ < MaxHistory) ? 1 : 0;
  }

  std::array<Vector, kSlots> f_{};
  int head_ = 0;
  int count_ = 0;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_ABM4_HPP
