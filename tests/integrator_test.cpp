// The ABM4 PECE stepper (MODEL.md section 5): convergence order, RK4
// start-up, the error estimate, and the variable-step (ADSBH) mode.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

// The stepper through separate vectors (the state, its compensation and the
// estimate's basis), as the tests below were written.
template <class Stepper, class System, typename S, class V>
std::uint32_t do_step(Stepper& stepper, System& sys, S t, S h, V& y, V& comp, V& err,
                      bool restart = false) {
  typename Stepper::Point point;
  point.y = y;
  point.compensation = comp;
  const std::uint32_t flags = step_in_place(stepper, sys, t, h, point, err, restart);
  y = point.y;
  comp = point.compensation;
  return flags;
}
template <class Stepper, class System, typename S, class V>
std::uint32_t do_step(Stepper& stepper, System& sys, S t, S h, const V& y, const V& comp, V& y_next,
                      V& comp_next, V& basis) {
  typename Stepper::Point from, to;
  from.y = y;
  from.compensation = comp;
  const std::uint32_t flags = stepper.step(sys, t, h, from, to);
  y_next = to.y;
  comp_next = to.compensation;
  basis = to.estimate_basis;
  return flags;
}
template <class Stepper, class V>
auto estimate_of(const Stepper& stepper, const V& basis, V& out) {
  typename Stepper::Point at;
  at.estimate_basis = basis;
  return stepper.error_estimate(at, out);
}

// y'' = -w^2 y as a first-order system; exact solution a rotation.
template <typename S>
struct Oscillator {
  using Vector = Eigen::Matrix<S, 2, 1>;
  S omega = S(1.3);
  int evaluations = 0;
  std::uint32_t operator()(S /*t*/, const Vector& y, Vector& dydt) {
    ++evaluations;
    dydt << y(1), -omega * omega * y(0);
    return 0;
  }
  static Eigen::Vector2d exact(double omega, double t, const Eigen::Vector2d& y0) {
    const double c = std::cos(omega * t), s = std::sin(omega * t);
    return {y0(0) * c + y0(1) / omega * s, -y0(0) * omega * s + y0(1) * c};
  }
};

template <typename S>
double oscillator_error(double h, double t_end) {
  Oscillator<S> sys;
  Abm4Stepper<S, 2> stepper;
  Eigen::Matrix<S, 2, 1> y(S(1), S(0.5)), comp = Eigen::Matrix<S, 2, 1>::Zero(), err;
  const int n = static_cast<int>(std::lround(t_end / h));
  for (int i = 0; i < n; ++i)
    do_step(stepper, sys, static_cast<S>(i * h), static_cast<S>(h), y, comp, err);
  return (y.template cast<double>() - Oscillator<S>::exact(1.3, t_end, {1, 0.5})).norm();
}

TEST(IntegratorTest, GlobalErrorFallsSixteenfoldWhenTheStepHalves) {
  // Double only: in float the errors at these steps sit at rounding level.
  const double e1 = oscillator_error<double>(0.1, 20);
  const double e2 = oscillator_error<double>(0.05, 20);
  const double e3 = oscillator_error<double>(0.025, 20);
  // Fourth order: 2^4 = 16; the ratio approaches it from a few percent away.
  RecordProperty("ratios", std::to_string(e1 / e2) + " " + std::to_string(e2 / e3));
  EXPECT_NEAR(e1 / e2, 16.0, 2.0) << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 16.0, 1.5) << e2 << " " << e3;
}

TEST(IntegratorTest, FourthOrderOnTheFullModelInVacuumRotation) {
  // The whole right-hand side (mass matrix, kinematics, Euler angles) on a
  // smooth motion: a spinning, nutating body with gravity in vacuum.
  auto run = [](double h) {
    Parameters<double> p = plain_parameters<double>();
    p.environment.air_density_kg_m3 = 0;
    InitialState<double> x0;
    x0.w_m_s = 5;
    x0.p_rad_s = 0.3;
    x0.q_rad_s = -0.2;
    x0.r_rad_s = 2.0;
    x0.theta_rad = 0.2;
    Simulator<double> sim;
    EXPECT_EQ(sim.init(p, plain_table<double>(), x0, h), Status::ok);
    const int n = static_cast<int>(std::lround(4.0 / h));
    for (int i = 0; i < n; ++i)
      EXPECT_TRUE(sim.step().ok());
    return StateVector<double>(sim.state());
  };
  const StateVector<double> ref = run(0.0025 / 4);
  const double e1 = (run(0.04) - ref).norm();
  const double e2 = (run(0.02) - ref).norm();
  const double e3 = (run(0.01) - ref).norm();
  RecordProperty("ratios", std::to_string(e1 / e2) + " " + std::to_string(e2 / e3));
  EXPECT_NEAR(e1 / e2, 16.0, 3.0) << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 16.0, 3.0) << e2 << " " << e3;
}

template <typename Scalar>
class StepperTest : public ::testing::Test {};
TYPED_TEST_SUITE(StepperTest, Scalars, );

TYPED_TEST(StepperTest, FirstThreeStepsAreRk4ThenAdams) {
  using S = TypeParam;
  using V = Eigen::Matrix<S, 2, 1>;
  Oscillator<S> sys;
  Abm4Stepper<S, 2> stepper;
  V y(S(1), S(0.5)), comp = V::Zero(), err = V::Zero();
  V independent = y;
  const S h = S(0.1);
  for (int i = 0; i < 6; ++i) {
    const int before = sys.evaluations;
    const std::uint32_t flags = do_step(stepper, sys, S(i) * h, h, y, comp, err);
    const int used = sys.evaluations - before;
    if (i < 3) {
      EXPECT_NE(flags & step_flag::startup, 0u) << i;
      // RK4 written out independently: k1..k4 on the same history point.
      const auto f = [&](const V& x) { return V(x(1), -sys.omega * sys.omega * x(0)); };
      const V k1 = f(independent), k2 = f(independent + h / 2 * k1),
              k3 = f(independent + h / 2 * k2), k4 = f(independent + h * k3);
      independent += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      EXPECT_NEAR(d(y(0)), d(independent(0)), 4 * d(std::numeric_limits<S>::epsilon()));
      EXPECT_NEAR(d(y(1)), d(independent(1)), 4 * d(std::numeric_limits<S>::epsilon()));
      // f(y0) once, then k2, k3, k4 and f(y_n+1) per step.
      EXPECT_EQ(used, i == 0 ? 5 : 4);
    } else {
      EXPECT_EQ(flags & step_flag::startup, 0u) << i;
      EXPECT_EQ(used, 2) << "PECE: two evaluations per step";
    }
    EXPECT_EQ(stepper.history_size(), std::min(i + 2, 5));
    EXPECT_GT(err.maxCoeff(), S(0)) << i;
  }
}

// The estimate on request is Milne's, written out independently: for the
// linear oscillator f(y) = A y, E = 19/270 |y_corr - y_pred| = 19/270 (3h/8)
// |f_pred - 4 f0 + 6 f1 - 4 f2 + f3| (the corrector's increment minus the
// predictor's), with f_pred = A y_pred; and the largest component returned
// is the vector's.
TYPED_TEST(StepperTest, EstimateOnRequestIsMilnesFromTheFourthDifference) {
  using S = TypeParam;
  using V = Eigen::Matrix<S, 2, 1>;
  Oscillator<S> sys;
  Abm4Stepper<S, 2, 5> stepper;
  V y(S(1), S(0.5)), comp = V::Zero(), y_next = V::Zero(), comp_next = V::Zero(), basis = V::Zero(),
                     estimate = V::Zero();
  const S h = S(0.1);
  std::vector<Eigen::Vector2d> derivatives;  // f at each accepted state, newest last
  const auto f_of = [&](const Eigen::Vector2d& x) {
    const double w = static_cast<double>(sys.omega);
    return Eigen::Vector2d(x(1), -w * w * x(0));
  };
  EXPECT_EQ(estimate_of(stepper, basis, estimate), S(0)) << "no step yet";
  EXPECT_EQ(estimate, V::Zero());
  derivatives.push_back(f_of(y.template cast<double>()));
  for (int i = 0; i < 12; ++i) {
    const std::uint32_t flags =
        do_step(stepper, sys, S(i) * h, h, y, comp, y_next, comp_next, basis);
    ASSERT_EQ(flags & step_flag::error_mask, 0u) << i;
    EXPECT_EQ((flags & step_flag::startup) != 0u, i < 3) << i;
    const S largest = estimate_of(stepper, basis, estimate);
    EXPECT_EQ(largest, estimate.maxCoeff()) << i;
    if (i >= 3) {
      const std::size_t n = derivatives.size();
      const Eigen::Vector2d f0 = derivatives[n - 1], f1 = derivatives[n - 2],
                            f2 = derivatives[n - 3], f3 = derivatives[n - 4];
      const double hd = static_cast<double>(h);
      const Eigen::Vector2d y_pred =
          y.template cast<double>() + hd / 24 * (55 * f0 - 59 * f1 + 37 * f2 - 9 * f3);
      const Eigen::Vector2d fourth = f_of(y_pred) - 4 * f0 + 6 * f1 - 4 * f2 + f3;
      const Eigen::Vector2d milne = (19.0 / 270.0 * 3.0 * hd / 8.0 * fourth).cwiseAbs();
      // The estimate is a difference of two increments of size about h |f|
      // (|f| <= 1.5 here), each rounded to a few ulps; and the fourth
      // difference of the stepper's f (16 roundings of f, weighted 1 4 6 4 1)
      // times 3h/8 19/270.
      const double tolerance = 16 * hd * d(std::numeric_limits<S>::epsilon());
      for (int c = 0; c < 2; ++c)
        EXPECT_NEAR(d(estimate(c)), milne(c), tolerance) << i << " " << c;
    }
    y = y_next;
    comp = comp_next;
    derivatives.push_back(f_of(y.template cast<double>()));
  }
}

// The oscillator, with one evaluation (counted from 0 since calls was last
// zeroed) that reports an error.
struct FailingAt {
  Oscillator<double> inner;
  int fail_at = -1;
  int calls = 0;
  std::uint32_t operator()(double t, const Eigen::Vector2d& y, Eigen::Vector2d& dydt) {
    inner(t, y, dydt);
    return calls++ == fail_at ? step_flag::state_not_finite : 0u;
  }
};

// The estimate is of the last successful step: a failed step, which writes
// the ring's spare and its own basis, changes neither what the kept basis
// and history give.
TEST(IntegratorTest, AFailedStepKeepsTheLastEstimate) {
  using V = Eigen::Vector2d;
  const double h = 0.05;
  for (int fail_at : {0, 1}) {  // at the predicted state, at f(y_next)
    FailingAt sys;
    Abm4Stepper<double, 2, 5> stepper;
    V y(1, 0.5), comp = V::Zero(), y_next = V::Zero(), comp_next = V::Zero(), basis = V::Zero(),
                 scratch = V::Zero(), before = V::Zero(), after = V::Zero();
    for (int i = 0; i < 10; ++i) {
      ASSERT_EQ(do_step(stepper, sys, i * h, h, y, comp, y_next, comp_next, basis) &
                    step_flag::error_mask,
                0u);
      y = y_next;
      comp = comp_next;
    }
    estimate_of(stepper, basis, before);
    ASSERT_GT(before.maxCoeff(), 0.0);
    sys.calls = 0;
    sys.fail_at = fail_at;
    EXPECT_NE(do_step(stepper, sys, 10 * h, h, y, comp, y_next, comp_next, scratch) &
                  step_flag::state_not_finite,
              0u);
    estimate_of(stepper, basis, after);
    EXPECT_EQ(after, before) << "fail at " << fail_at;
  }
}

// The simulator's estimate on request: the largest component is the
// vector's, in start-up and after, and the full model's is positive.
TYPED_TEST(StepperTest, SimulatorEstimateOnRequestHasItsLargestComponent) {
  using S = TypeParam;
  const ReferenceCase<S> ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  EXPECT_EQ(sim.max_error_estimate(), S(0)) << "no step yet";
  for (int n = 0; n < 50; ++n) {
    ASSERT_TRUE(sim.step().ok()) << n;
    EXPECT_EQ(sim.max_error_estimate(), sim.error_estimate().maxCoeff()) << n;
    EXPECT_GT(sim.max_error_estimate(), S(0)) << n;
  }
  ASSERT_EQ(sim.reset(), Status::ok);
  EXPECT_EQ(sim.max_error_estimate(), S(0)) << "after reset";
}

TYPED_TEST(StepperTest, OverflowIsAnErrorAndNothingIsCommitted) {
  using S = TypeParam;
  using V = Eigen::Matrix<S, 1, 1>;
  // Finite derivatives that carry the state past the largest finite value.
  struct Runaway {
    std::uint32_t operator()(S /*t*/, const V& /*y*/, V& dydt) {
      dydt(0) = std::numeric_limits<S>::max() / S(2);
      return 0;
    }
  } sys;
  Abm4Stepper<S, 1> stepper;
  V y(std::numeric_limits<S>::max() * S(0.75)), comp = V::Zero(), err = V::Zero();
  const V before = y;
  const std::uint32_t flags = do_step(stepper, sys, S(0), S(1), y, comp, err);
  EXPECT_NE(flags & step_flag::state_not_finite, 0u);
  EXPECT_EQ(status_from_flags(flags), Status::state_not_finite);
  EXPECT_EQ(d(y(0)), d(before(0)));
  EXPECT_EQ(stepper.history_size(), 0);  // as before the call: nothing committed
}

// Two copies of a stepper on the oscillator, stepped alike; the first can
// be made to fail one evaluation of a step.
template <class Stepper>
struct Twins {
  using V = Eigen::Vector2d;
  static constexpr double h = 0.05;
  FailingAt a, b;
  Stepper sa, sb;
  V ya{1, 0.5}, yb{1, 0.5}, ca = V::Zero(), cb = V::Zero(), ea, eb;

  // Steps [from, to) on both; the first's flags or-ed.
  std::uint32_t step_both(int from, int to) {
    std::uint32_t flags = 0;
    for (int i = from; i < to; ++i) {
      flags |= do_step(sa, a, i * h, h, ya, ca, ea);
      do_step(sb, b, i * h, h, yb, cb, eb);
    }
    return flags;
  }
  // Step i on the first only, restarted, its evaluation fail_at failing: it
  // reports the failure and changes neither the state nor the compensation.
  void failed_restart(int i, int fail_at) {
    a.calls = 0;
    a.fail_at = fail_at;
    const V y_before = ya, c_before = ca;
    const std::uint32_t flags = do_step(sa, a, i * h, h, ya, ca, ea, true);
    EXPECT_NE(flags & step_flag::state_not_finite, 0u);
    EXPECT_EQ(ya, y_before);
    EXPECT_EQ(ca, c_before);
    a.fail_at = -1;
  }
};

// A step asked to restart the history (a wind discontinuity) that fails
// keeps the old history: the steps after it are exactly those of a stepper
// that never saw it.
TEST(IntegratorTest, AFailedRestartedStepKeepsTheHistory) {
  for (int fail_at : {0, 2, 4}) {  // in the start, in RK4, at f(y_next)
    Twins<Abm4Stepper<double, 2>> t;
    t.step_both(0, 10);
    ASSERT_FALSE(t.sa.in_startup());
    t.failed_restart(10, fail_at);
    EXPECT_EQ(t.sa.history_size(), 5) << "fail at " << fail_at;
    EXPECT_EQ(t.step_both(10, 20) & step_flag::startup, 0u);
    EXPECT_EQ(t.ya, t.yb) << "fail at " << fail_at;
  }
  // And one that succeeds is a start-up step with a new history.
  FailingAt c;
  Abm4Stepper<double, 2> sc;
  Eigen::Vector2d y(1, 0.5), comp = Eigen::Vector2d::Zero(), err;
  const double h = 0.05;
  for (int i = 0; i < 10; ++i)
    do_step(sc, c, i * h, h, y, comp, err);
  const std::uint32_t flags = do_step(sc, c, 10 * h, h, y, comp, err, true);
  EXPECT_NE(flags & step_flag::startup, 0u);
  EXPECT_NE(flags & step_flag::history_restarted, 0u);
  EXPECT_EQ(sc.history_size(), 2);
}

// The same for Rk4Stepper, which keeps one derivative: a restart within the
// step puts the new k1 in the spare slot, so the last evaluation must not
// go into the slot that holds the old one. Evaluations: k1, k2, k3, k4,
// f(y_next).
TEST(IntegratorTest, AFailedRestartedRk4StepKeepsTheHistory) {
  for (int fail_at : {0, 2, 4}) {
    Twins<Rk4Stepper<double, 2>> t;
    ASSERT_EQ(t.sa.start(t.a, 0.0, t.ya), 0u);
    ASSERT_EQ(t.sb.start(t.b, 0.0, t.yb), 0u);
    t.step_both(0, 5);
    t.failed_restart(5, fail_at);
    // Without a restart the next steps take the kept derivative as k1.
    t.step_both(5, 10);
    EXPECT_EQ(t.ya, t.yb) << "fail at " << fail_at;
    EXPECT_EQ(t.ca, t.cb) << "fail at " << fail_at;
  }
}

TEST(IntegratorTest, MilneEstimateTracksTheLocalError) {
  // The local error of a step is the distance, at t_n+1, between the step's
  // result and the exact solution through (t_n, y_n).
  Oscillator<double> sys;
  Abm4Stepper<double, 2> stepper;
  Eigen::Vector2d y(1, 0.5), comp = Eigen::Vector2d::Zero(), err = Eigen::Vector2d::Zero();
  const double h = 0.05;
  double worst_ratio = 0, best_ratio = 1e9;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector2d before = y + (-comp);  // the compensated state
    do_step(stepper, sys, i * h, h, y, comp, err);
    if (i < 3) continue;  // start-up has its own (conservative) estimate
    const double local = (y - Oscillator<double>::exact(1.3, h, before)).norm();
    const double estimate = err.norm();
    worst_ratio = std::max(worst_ratio, estimate / local);
    best_ratio = std::min(best_ratio, estimate / local);
  }
  // "Within a factor of a few": the estimate neither hides nor inflates the error.
  RecordProperty("estimate_over_error",
                 std::to_string(best_ratio) + " to " + std::to_string(worst_ratio));
  EXPECT_LT(worst_ratio, 3.0);
  EXPECT_GT(best_ratio, 1.0 / 3.0);
}

TEST(IntegratorTest, StartupEstimateIsConservative) {
  Oscillator<double> sys;
  Abm4Stepper<double, 2> stepper;
  Eigen::Vector2d y(1, 0.5), comp = Eigen::Vector2d::Zero(), err = Eigen::Vector2d::Zero();
  const double h = 0.05;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d before = y;
    do_step(stepper, sys, i * h, h, y, comp, err);
    const double local = (y - Oscillator<double>::exact(1.3, h, before)).norm();
    EXPECT_GT(err.norm(), local) << i;
    EXPECT_LT(err.norm(), 1e-3);
  }
}

// y' = exp(-((t - 5) / 0.05)^2): flat, then a sharp bump, then flat again.
struct Bump {
  using Vector = Eigen::Matrix<double, 1, 1>;
  std::uint32_t operator()(double t, const Vector& /*y*/, Vector& dydt) {
    const double x = (t - 5) / 0.05;
    dydt(0) = std::exp(-x * x);
    return 0;
  }
  static double exact(double t) {
    return 0.05 * std::sqrt(kPi<double>) / 2 * (std::erf((t - 5) / 0.05) + std::erf(5 / 0.05));
  }
};

TEST(IntegratorTest, VariableStepHalvesAtTheBumpAndDoublesAfterIt) {
  double previous_error = 1;
  for (double tol : {1e-8, 1e-10}) {
    VariableStepOptions<double> o;
    o.max_step_s = 1.0;
    o.initial_step_s = 0.25;
    o.absolute_tolerance = tol;
    VariableStepIntegrator<double, 1> integrator;
    ASSERT_EQ(integrator.init(o, 0.0, Bump::Vector::Zero()), Status::ok);
    Bump sys;
    ASSERT_EQ(integrator.advance_to(sys, 10.0), Status::ok);
    EXPECT_EQ(integrator.time_s(), 10.0);  // lands exactly on the target
    const auto& st = integrator.statistics();
    EXPECT_GT(st.halvings, 3u);
    EXPECT_GT(st.doublings, 3u);
    EXPECT_EQ(integrator.current_step_s(), 1.0);  // back to the largest step
    // The global error is at most the sum of the accepted local errors, each
    // estimated below tol; and it follows the tolerance down (measured:
    // 1.3e-7 at 1e-8 in 162 steps, 1.7e-9 at 1e-10 in 354).
    const double error = std::abs(integrator.state()(0) - Bump::exact(10.0));
    EXPECT_LT(error, static_cast<double>(st.accepted) * tol) << "tol " << tol;
    EXPECT_LT(error, previous_error / 10) << "tol " << tol;
    previous_error = error;
  }
  // Off-grid targets are refused.
  VariableStepOptions<double> o;
  o.max_step_s = 1.0;
  VariableStepIntegrator<double, 1> integrator;
  ASSERT_EQ(integrator.init(o, 0.0, Bump::Vector::Zero()), Status::ok);
  Bump sys;
  EXPECT_EQ(integrator.advance_to(sys, 2.5), Status::time_not_on_grid);
  o.absolute_tolerance = 0;
  EXPECT_EQ(integrator.init(o, 0.0, Bump::Vector::Zero()), Status::tolerance_invalid);
  // Each option on its own, from one that is accepted.
  VariableStepOptions<double> good;
  good.max_step_s = 1.0;
  ASSERT_EQ(integrator.init(good, 0.0, Bump::Vector::Zero()), Status::ok);
  const double not_a_number = std::numeric_limits<double>::quiet_NaN();
  const double infinite = std::numeric_limits<double>::infinity();
  const struct {
    void (*change)(VariableStepOptions<double>&, double, double);
    Status expected;
    const char* what;
  } cases[] = {
      {[](auto& v, double n, double) { v.absolute_tolerance = n; }, Status::tolerance_invalid,
       "absolute NaN"},
      {[](auto& v, double n, double) { v.relative_tolerance = n; }, Status::tolerance_invalid,
       "relative NaN"},
      {[](auto& v, double, double) { v.absolute_tolerance = -1e-9; }, Status::tolerance_invalid,
       "absolute negative"},
      {[](auto& v, double, double) { v.relative_tolerance = -1e-9; }, Status::tolerance_invalid,
       "relative negative"},
      {[](auto& v, double, double) { v.absolute_tolerance = v.relative_tolerance = 0; },
       Status::tolerance_invalid, "both zero"},
      {[](auto& v, double n, double) { v.doubling_ratio = n; }, Status::tolerance_invalid,
       "doubling ratio NaN"},
      {[](auto& v, double, double) { v.doubling_ratio = 0; }, Status::tolerance_invalid,
       "doubling ratio 0"},
      {[](auto& v, double, double) { v.doubling_ratio = 1; }, Status::tolerance_invalid,
       "doubling ratio 1"},
      {[](auto& v, double, double i) { v.max_step_s = i; }, Status::step_size_invalid,
       "largest step infinite"},
      {[](auto& v, double, double) { v.max_step_s = 0; }, Status::step_size_invalid,
       "largest step 0"},
      {[](auto& v, double, double) { v.max_halvings = -1; }, Status::step_size_invalid,
       "halvings -1"},
      {[](auto& v, double, double) { v.max_halvings = 41; }, Status::step_size_invalid,
       "halvings 41"},
      {[](auto& v, double n, double) { v.initial_step_s = n; }, Status::step_size_invalid,
       "first step NaN"},
      {[](auto& v, double, double) { v.initial_step_s = -0.25; }, Status::step_size_invalid,
       "first step negative"},
  };
  for (const auto& c : cases) {
    VariableStepOptions<double> changed = good;
    c.change(changed, not_a_number, infinite);
    EXPECT_EQ(integrator.init(changed, 0.0, Bump::Vector::Zero()), c.expected) << c.what;
  }
  EXPECT_EQ(integrator.init(good, 0.0, Bump::Vector::Constant(not_a_number)),
            Status::initial_state_not_finite);
  EXPECT_EQ(integrator.advance_to(sys, 1.0), Status::not_initialised);  // the failed init
}

TEST(IntegratorTest, VariableStepReportsUnderflowAndKeepsTheState) {
  VariableStepOptions<double> o;
  o.max_step_s = 1.0;
  o.max_halvings = 2;  // smallest step 0.25: far too coarse for the bump
  o.absolute_tolerance = 1e-12;
  VariableStepIntegrator<double, 1> integrator;
  ASSERT_EQ(integrator.init(o, 0.0, Bump::Vector::Zero()), Status::ok);
  Bump sys;
  EXPECT_EQ(integrator.advance_to(sys, 10.0), Status::step_size_underflow);
  EXPECT_LT(integrator.time_s(), 5.0);
  EXPECT_TRUE(std::isfinite(integrator.state()(0)));
}

TYPED_TEST(StepperTest, VariableStepSimulatorMatchesTheFixedStepRun) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  VariableStepOptions<S> o;
  o.max_step_s = S(0.1);
  o.absolute_tolerance = is_float<S> ? S(1e-5) : S(1e-8);
  VariableStepSimulator<S> var;
  ASSERT_EQ(var.init(ref.params, ref.table, ref.initial, o), Status::ok);
  Simulator<S> fixed;
  ASSERT_EQ(fixed.init(ref.params, ref.table, ref.initial, S(0.0025)), Status::ok);
  for (int k = 1; k <= 100; ++k) {  // 10 s
    ASSERT_EQ(var.advance_to(S(k) * S(0.1)), Status::ok) << k;
    for (int i = 0; i < 40; ++i)
      ASSERT_TRUE(fixed.step().ok());
  }
  EXPECT_NEAR(d(var.time_s()), 10.0, 1e-5);
  const double dz = std::abs(d(var.state()(state::z1)) - d(fixed.state()(state::z1)));
  const double dth = std::abs(d(var.state()(state::theta)) - d(fixed.state()(state::theta)));
  // Both are integration-accurate; the fixed run's own error at h = 0.0025
  // is ~1e-7 m here, so the difference is the variable run's error.
  EXPECT_LT(dz, is_float<S> ? 5e-3 : 1e-4);
  EXPECT_LT(dth, is_float<S> ? 1e-4 : 1e-5);
  EXPECT_GT(var.statistics().doublings + var.statistics().halvings, 0u);
  EXPECT_NEAR(
      d(var.outputs().attitude_rad),
      std::acos(std::cos(d(var.state()(state::theta))) * std::cos(d(var.state()(state::phi)))),
      1e-6);
}

}  // namespace
}  // namespace chutedyn::test

namespace chutedyn::test {
namespace {

// The stepper as a policy: fixed-step RK4 flies the same drop as ABM4 to
// within the fourth order's error, and is fourth order itself.
TEST(StepperPolicy, Rk4FliesTheSameDropWithinTheOrdersError) {
  // The order on the smooth motion of the vacuum test above (a table's
  // breakpoints cap any method's observed order on a drop).
  auto spin = [](double h) {
    Parameters<double> p = plain_parameters<double>();
    p.environment.air_density_kg_m3 = 0;
    InitialState<double> x0;
    x0.w_m_s = 5;
    x0.p_rad_s = 0.3;
    x0.q_rad_s = -0.2;
    x0.r_rad_s = 2.0;
    x0.theta_rad = 0.2;
    Simulator<double, StillAir<double>, AttitudeForm::euler, Rk4> sim;
    EXPECT_EQ(sim.init(p, plain_table<double>(), x0, h), Status::ok);
    const int n = static_cast<int>(std::lround(4.0 / h));
    for (int i = 0; i < n; ++i)
      EXPECT_TRUE(sim.step().ok());
    return StateVector<double>(sim.state());
  };
  const StateVector<double> spin_ref = spin(0.0025 / 4);
  const double s1 = (spin(0.04) - spin_ref).norm();
  const double s2 = (spin(0.02) - spin_ref).norm();
  RecordProperty("ratio", std::to_string(s1 / s2));
  EXPECT_NEAR(s1 / s2, 16.0, 3.0) << s1 << " " << s2;

  // The same drop: both methods within their (fourth-order) error of a
  // run at a sixteenth of the step, and so within that of each other.
  const auto ref = load_reference<double>("aeroconical-still-air.json");
  const auto fly = [&](auto& sim, double h) {
    EXPECT_EQ(sim.init(ref.params, ref.table, ref.initial, h), Status::ok);
    const int n = static_cast<int>(std::lround(20.0 / h));
    for (int i = 0; i < n; ++i)
      EXPECT_TRUE(sim.step().ok());
    return StateVector<double>(sim.state());
  };
  Simulator<double> fine;
  const StateVector<double> exact = fly(fine, 0.01 / 16);
  Simulator<double, StillAir<double>, AttitudeForm::euler, Rk4> rk4;
  Simulator<double> abm4;
  const StateVector<double> rk4_at = fly(rk4, 0.01);
  const double e_rk4 = (rk4_at - exact).norm();
  const double e_abm4 = (fly(abm4, 0.01) - exact).norm();
  RecordProperty("errors", std::to_string(e_rk4) + " " + std::to_string(e_abm4));
  EXPECT_LT((rk4_at - abm4.state()).norm(), 2 * std::max(e_rk4, e_abm4));
  EXPECT_LT(e_rk4, 1e-5);
  EXPECT_LT(e_abm4, 1e-5);
}

// RK4 as a policy honours the stepper contract: a failed step changes
// nothing, a snapshot repeats the run bit for bit, its estimate is the
// embedded third-order one.
TEST(StepperPolicy, Rk4KeepsTheSimulatorsContract) {
  const auto ref = load_reference<double>("flat-circular-gust.json");
  const auto gust = HalfSineGust<double>::make(12.192, 4, 10, Vector3<double>(0, 1, 0));
  using Sim = Simulator<double, HalfSineGust<double>, AttitudeForm::euler, Rk4>;
  Sim sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, 0.01, gust), Status::ok);
  EXPECT_FALSE(sim.in_startup());
  EXPECT_EQ(sim.max_error_estimate(), 0.0);
  for (int i = 0; i < 300; ++i)
    ASSERT_TRUE(sim.step().ok());
  EXPECT_GT(sim.max_error_estimate(), 0.0);
  EXPECT_LT(sim.max_error_estimate(), 1e-6);
  std::vector<unsigned char> snapshot(sim.snapshot_size());
  ASSERT_EQ(sim.snapshot(snapshot.data(), snapshot.size()), Status::ok);
  std::vector<StateVector<double>> first;
  for (int i = 0; i < 900; ++i) {  // through the gust
    ASSERT_TRUE(sim.step().ok());
    first.push_back(sim.state());
  }
  ASSERT_EQ(sim.restore(snapshot.data(), snapshot.size()), Status::ok);
  for (int i = 0; i < 900; ++i) {
    ASSERT_TRUE(sim.step().ok());
    ASSERT_EQ(std::memcmp(&first[static_cast<std::size_t>(i)], &sim.state(), sizeof first[0]), 0)
        << i;
  }
  // A state the derivatives cannot take: refused, nothing changed.
  const StateVector<double> before = sim.state();
  StateVector<double> vertical = before;
  vertical(state::theta) = kPi<double> / 2;
  EXPECT_EQ(sim.set_state(vertical), Status::euler_singularity);
  EXPECT_EQ(std::memcmp(&before, &sim.state(), sizeof before), 0);
  // A snapshot of the other stepper is another configuration's.
  Simulator<double, HalfSineGust<double>> abm4;
  ASSERT_EQ(abm4.init(ref.params, ref.table, ref.initial, 0.01, gust), Status::ok);
  EXPECT_EQ(abm4.restore(snapshot.data(), snapshot.size()), Status::snapshot_config_mismatch);
}

}  // namespace
}  // namespace chutedyn::test
