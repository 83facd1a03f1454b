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
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/detail/compensated_sum.hpp"
#include "chutedyn/detail/fused.hpp"
#include "chutedyn/detail/numerics.hpp"
#include "chutedyn/integrate/rk4.hpp"

namespace chutedyn {

// MaxHistory: 5 for fixed steps (the method reads four derivatives, the
// last step's error estimate a fifth); 7 lets the variable-step mode double
// the step by taking every other point.
template <typename Scalar, int N, int MaxHistory = 5>
class Abm4Stepper {
  static_assert(MaxHistory >= 5, "ABM4 needs four derivatives, its error estimate a fifth");
  static_assert(MaxHistory <= 15, "history too long for the ring");

 public:
  using Vector = Eigen::Matrix<Scalar, N, 1>;

  // Unused slots hold zeros, not indeterminate values: snapshots and
  // copies of a fresh stepper are then fully defined.
  Abm4Stepper() {
    for (Vector& v : f_)
      v.setZero();
  }

  // Forgets the history: the next step starts again with RK4.
  void restart() {
    count_ = 0;
    last_kind_ = kEstimateNone;
  }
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

  // One step of size h from (t, y), written to y_next and its compensation
  // (see compensated_sum.hpp) to comp_next; the inputs are not changed, so
  // the caller commits the step by switching to the outputs (Simulator
  // keeps two buffers and flips between them: no copy per step). The
  // history advances only on success. If any evaluation reports an error
  // bit its flags return, the history is as before (and the outputs are
  // scratch). restart_history starts the step with a new history (RK4), as
  // restart() would, but only once the step succeeds.
  //
  // The step does not compute its error estimate: it writes to
  // estimate_basis the one derivative the estimate needs besides the
  // history (the predicted derivative of a PECE step, RK4's k4 in
  // start-up), which the caller keeps with the other outputs, and
  // error_estimate() computes the estimate from it when asked. A step then
  // costs nothing for an estimate nobody reads (111 instructions of a
  // Cortex-M4F step, measured).
  template <class System>
  std::uint32_t do_step(System& sys, Scalar t, Scalar h, const Vector& y,
                        const Vector& compensation, Vector& y_next, Vector& comp_next,
                        Vector& estimate_basis, bool restart_history = false) {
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
    Vector startup_f_next;  // start-up only
    Scalar state_sum = 0;   // of y_next: finite if and only if every component is
    if (startup) {
      // Start-up: classic RK4. Its estimate compares it with the embedded
      // third-order solution y + h/6 (k1 + 2 k2 + 2 k3 + f(y_next)), which
      // costs no evaluation: E = h/6 |k4 - f(y_next)|. It estimates the
      // third-order error, so it over-states RK4's own (it is conservative).
      flags |= step_flag::startup;
      Vector increment;
      flags |= rk4_increment(sys, t, y, f(0), h, increment, estimate_basis);  // k4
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
      const Coefficients k(h);
      Vector y_pred, corrector_rest;
      Vector& f_pred = estimate_basis;
      if constexpr (kWholeVectors) {
        // The same operations in the same order as the loops below (unfused),
        // as whole-vector Eigen expressions: SIMD on the host (3 packets of
        // float, 6 of double).
        y_pred = y + (((k.p0 * f0 + k.p1 * f1) + k.p2 * f2) + k.p3 * f3);
        corrector_rest = (k.c0 * f0 + k.c1 * f1) + k.h24 * f2;
        flags |= sys(t + h, y_pred, f_pred);
        if ((flags & step_flag::error_mask) != 0u) return fail(flags);
        const Vector corrected = (k.c_pred * f_pred + corrector_rest) - compensation;
        y_next = y + corrected;
        comp_next = (y_next - y) - corrected;
        state_sum = y_next.sum();
      } else {
        // Plain loops over the components: on the Cortex-M (no SIMD) the
        // whole-vector expressions store every temporary and cost 70
        // instructions per step more (M4F float; measured).
#pragma GCC unroll 12
        for (int i = 0; i < N; ++i) {
          const Scalar a = f0(i), b = f1(i), c = f2(i), d = f3(i);
          y_pred(i) = y(i) + predictor_increment(k, a, b, c, d);
          corrector_rest(i) = corrector_part(k, a, b, c);
        }
        flags |= sys(t + h, y_pred, f_pred);
        if ((flags & step_flag::error_mask) != 0u) return fail(flags);
          // Correct (compensated sum, see compensated_sum.hpp).
#pragma GCC unroll 12
        for (int i = 0; i < N; ++i) {
          const Scalar corrected =
              mul_add(k.c_pred, f_pred(i), corrector_rest(i)) - compensation(i);
          const Scalar next = y(i) + corrected;
          comp_next(i) = (next - y(i)) - corrected;
          y_next(i) = next;
          state_sum += next;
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
    // The newest derivative is kept for the steps to come, so it is tested
    // for non-finite values: by the system, if it takes the request (its
    // values are still in registers there: 14 instructions fewer per
    // Cortex-M4F step, measured), or here. The step's other derivatives
    // need no test of their own: one that is not finite makes y_next not
    // finite, tested above.
    Vector& f_next = startup ? startup_f_next : slot(1);
    if constexpr (kSystemChecks<System>) {
      flags |= sys(t + h, y_next, f_next, true);
      if ((flags & step_flag::error_mask) != 0u) return fail(flags);
    } else {
      flags |= sys(t + h, y_next, f_next);
      if ((flags & step_flag::error_mask) != 0u) return fail(flags);
      if (!std::isfinite(f_next.sum())) return fail(flags | step_flag::state_not_finite);
    }
    if (startup) slot(1) = f_next;
    advance();
    last_h_ = h;
    last_kind_ = startup ? kEstimateStartup : kEstimateAdams;
    return flags;
  }

  // The per-component local error estimate of the last successful step,
  // written to out; returns its largest component. estimate_basis is what
  // that step wrote there; the rest comes from the history, so the
  // estimate is valid until the history changes (the next successful step,
  // a restart, halve_history, double_history) and a failed step does not
  // change it (it writes only the ring's spare). Zero before the first
  // step of a history.
  //
  // PECE (Milne): E = 19/270 |y_corr - y_pred|, taken as the difference of
  // the corrector's and the predictor's increments (both small numbers: the
  // estimate is free of the rounding of a large state), the operations of
  // the step's own sums. Start-up: RK4 against the embedded third-order
  // solution y + h/6 (k1 + 2 k2 + 2 k3 + f(y_next)), E = h/6 |k4 -
  // f(y_next)|; it estimates the third-order error, so it over-states RK4's
  // own (it is conservative).
  Scalar error_estimate(const Vector& estimate_basis, Vector& out) const {
    Scalar largest = 0;
    if (last_kind_ == kEstimateStartup) {
      out = ((last_h_ / Scalar(6)) * (estimate_basis - f(0))).cwiseAbs();
      return out.maxCoeff();
    }
    if (last_kind_ != kEstimateAdams || count_ < 5) {
      out.setZero();
      return largest;
    }
    // The step's f0..f3 are now one further back.
    const Coefficients k(last_h_);
    const Scalar milne = Scalar(19) / Scalar(270);
    const Vector& f0 = f(1);
    const Vector& f1 = f(2);
    const Vector& f2 = f(3);
    const Vector& f3 = f(4);
    for (int i = 0; i < N; ++i) {
      const Scalar a = f0(i), b = f1(i), c = f2(i), d = f3(i);
      const Scalar corrector = mul_add(k.c_pred, estimate_basis(i), corrector_part(k, a, b, c));
      const Scalar error = std::abs(milne * (corrector - predictor_increment(k, a, b, c, d)));
      out(i) = error;
      largest = Numerics<Scalar>::larger(largest, error);
    }
    return largest;
  }

  // The same step in place: y, compensation and error_estimate change only
  // on success (copies through temporaries; for callers that keep one
  // state, such as the variable-step driver and the tests).
  template <class System>
  std::uint32_t do_step(System& sys, Scalar t, Scalar h, Vector& y, Vector& compensation,
                        Vector& error_estimate, bool restart_history = false) {
    Vector y_next = Vector::Zero(), comp_next = Vector::Zero(), basis = Vector::Zero();
    const std::uint32_t flags =
        do_step(sys, t, h, static_cast<const Vector&>(y), static_cast<const Vector&>(compensation),
                y_next, comp_next, basis, restart_history);
    if ((flags & step_flag::error_mask) != 0u) return flags;
    y = y_next;
    compensation = comp_next;
    this->error_estimate(basis, error_estimate);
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
    last_kind_ = kEstimateNone;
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
    last_kind_ = kEstimateNone;
    return true;
  }

  // The history for snapshots (snapshot.hpp), newest first, in a canonical
  // form: the count, then MaxHistory derivatives with zeros beyond the
  // count (the ring's position and its spare slot are not state).
  // Then what error_estimate() needs besides the caller's basis: the kind
  // of the last step and its size.
  template <class Archive>
  void serialize_state(Archive& a) {
    a.bounded(count_, MaxHistory + 1);
    if constexpr (Archive::loading) head_ = 0;
    for (int back = 0; back < MaxHistory; ++back) {
      Vector v = back < count_ ? f(back) : Vector::Zero();
      a(v);
      if constexpr (Archive::loading) f(back) = v;
    }
    a.bounded(last_kind_, kEstimateKinds);
    a(last_h_);
  }

  // Newest derivative, f(t_n, y_n); valid when history_size() > 0.
  const Vector& newest_derivative() const {
    return f(0);
  }

 private:
  // One spare for the step in progress, rounded up to a power of two so
  // that the ring's index is a mask (7 instructions fewer per Cortex-M4F
  // step than the wrap by compares).
  static constexpr int kSlots = MaxHistory + 1 <= 8 ? 8 : 16;
  // What the last successful step was, for error_estimate().
  static constexpr int kEstimateNone = 0, kEstimateStartup = 1, kEstimateAdams = 2,
                       kEstimateKinds = 3;

  // The method's coefficients scaled by h. The predictor: h/24 (55 f0 - 59
  // f1 + 37 f2 - 9 f3); the corrector: h/24 (9 f_pred + 19 f0 - 5 f1 + f2).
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
  // One component of the predictor's increment, and of the corrector's
  // without its predicted-derivative term (the step and the estimate share
  // these, so the estimate repeats the step's arithmetic exactly).
  static Scalar predictor_increment(const Coefficients& k, Scalar a, Scalar b, Scalar c, Scalar d) {
    return mul_add(k.p3, d, mul_add(k.p2, c, mul_add(k.p1, b, k.p0 * a)));
  }
  static Scalar corrector_part(const Coefficients& k, Scalar a, Scalar b, Scalar c) {
    return mul_add(k.h24, c, mul_add(k.c1, b, k.c0 * a));
  }
  // Whether the system takes a fourth argument, check_finite: true asks it
  // to flag step_flag::state_not_finite when its derivative is not finite.
  template <class System, class = void>
  struct SystemChecks : std::false_type {};
  template <class System>
  struct SystemChecks<
      System, std::void_t<decltype(std::declval<System&>()(Scalar(0), std::declval<const Vector&>(),
                                                           std::declval<Vector&>(), true))>>
      : std::true_type {};
  template <class System>
  static constexpr bool kSystemChecks = SystemChecks<System>::value;

  // Whole-vector expressions where Eigen has SIMD and nothing is fused
  // (fused.hpp: they would not fuse like the loops).
#ifdef EIGEN_VECTORIZE
  static constexpr bool kWholeVectors = !kFusedMultiplyAdd<Scalar>;
#else
  static constexpr bool kWholeVectors = false;
#endif

  // back = 0 is the newest entry; back = -1 (slot(1)) the spare.
  int index(int back) const {
    return (head_ - back) & (kSlots - 1);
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
  int last_kind_ = kEstimateNone;
  Scalar last_h_ = 0;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_ABM4_HPP
