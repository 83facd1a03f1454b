// What the caller can get wrong, and what the simulator does about it: a
// named status, never a NaN, and the state before a failed step kept.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename Scalar>
class FaultsTest : public ::testing::Test {};
TYPED_TEST_SUITE(FaultsTest, Scalars, );

// Still air, except NaN in one component from a given time on.
template <typename S>
struct FaultyWind {
  S bad_from_s = S(1.005);  // the step to t = 1.01 s sees it
  int component = 1;
  S value = std::numeric_limits<S>::quiet_NaN();
  Vector3<S> operator()(S t, const Vector3<S>& /*x*/) const {
    Vector3<S> w = Vector3<S>::Zero();
    if (t >= bad_from_s) w(component) = value;
    return w;
  }
};

template <typename S>
void expect_same(const StateVector<S>& a, const StateVector<S>& b) {
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(d(a(i)), d(b(i))) << "component " << i;
}

TYPED_TEST(FaultsTest, NonFiniteWindStopsTheStepAndKeepsTheState) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  for (S bad : {std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity()}) {
    Simulator<S, FaultyWind<S>> sim;
    FaultyWind<S> wind;
    wind.value = bad;
    ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), wind), Status::ok);
    while (sim.time_s() < S(0.995))
      ASSERT_TRUE(sim.step().ok());
    const StateVector<S> before = sim.state();
    const auto steps = sim.step_count();
    const StepResult<S> r = sim.step();
    EXPECT_EQ(r.status, Status::wind_not_finite);
    EXPECT_NE(r.flags & step_flag::wind_not_finite, 0u);
    expect_same<S>(sim.state(), before);
    EXPECT_EQ(sim.step_count(), steps);
    EXPECT_TRUE(std::isfinite(d(sim.outputs().air.airspeed_c_m_s())));
    // When the wind is good again the run goes on from the kept state.
    sim.wind().bad_from_s = S(1e9);
    EXPECT_TRUE(sim.step().ok());
    EXPECT_TRUE(std::isfinite(d(sim.state().sum())));
  }
  // A bad wind at t0 is refused by init.
  Simulator<S, FaultyWind<S>> sim;
  FaultyWind<S> wind;
  wind.bad_from_s = S(0);
  EXPECT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), wind), Status::wind_not_finite);
  EXPECT_FALSE(sim.initialised());
  EXPECT_EQ(sim.step().status, Status::not_initialised);
}

TYPED_TEST(FaultsTest, EulerSingularityIsReportedAndTheStateKept) {
  using S = TypeParam;
  Parameters<S> p = plain_parameters<S>();
  p.environment.air_density_kg_m3 = 0;
  p.environment.gravity_m_s2 = 0;
  InitialState<S> x0;
  x0.theta_rad = deg_to_rad(S(80));
  x0.q_rad_s = S(1);            // pitching up through 90 deg in ~0.17 s
  x0.u_m_s = -S(450) / S(108);  // mass centre at rest: a pure rotation
  Simulator<S> sim;
  ASSERT_EQ(sim.init(p, plain_table<S>(), x0, S(0.01)), Status::ok);
  StepResult<S> r;
  StateVector<S> before;
  int n = 0;
  do {
    before = sim.state();
    r = sim.step();
  } while (r.ok() && ++n < 1000);
  EXPECT_EQ(r.status, Status::euler_singularity);
  EXPECT_NE(r.flags & step_flag::euler_singularity, 0u);
  expect_same<S>(sim.state(), before);
  // It stopped just before 90 deg, with a finite state.
  EXPECT_LT(std::abs(d(before(state::theta))), kPi<double> / 2);
  EXPECT_GT(d(before(state::theta)), deg_to_rad(89.0) - 0.02);
  EXPECT_TRUE(std::isfinite(d(before.sum())));
  // Starting at the singularity is refused at once.
  x0.theta_rad = kPi<S> / 2;
  EXPECT_EQ(sim.init(p, plain_table<S>(), x0, S(0.01)), Status::euler_singularity);
}

TYPED_TEST(FaultsTest, BadInitialisationArgumentsAreNamed) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S> sim;
  EXPECT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0)), Status::step_size_invalid);
  EXPECT_EQ(sim.init(ref.params, ref.table, ref.initial, -S(0.01)), Status::step_size_invalid);
  EXPECT_EQ(sim.init(ref.params, ref.table, ref.initial, std::numeric_limits<S>::quiet_NaN()),
            Status::step_size_invalid);
  InitialState<S> bad = ref.initial;
  bad.w_m_s = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(sim.init(ref.params, ref.table, bad, S(0.01)), Status::initial_state_not_finite);
  EXPECT_EQ(sim.set_state(StateVector<S>::Zero()), Status::not_initialised);
  EXPECT_EQ(sim.reset(), Status::not_initialised);
  Simulator<S, HalfSineGust<S>> gusty;
  const auto no_duration = HalfSineGust<S>::make(S(12), S(0), S(10), Vector3<S>(0, 1, 0));
  EXPECT_EQ(gusty.init(ref.params, ref.table, ref.initial, S(0.01), no_duration),
            Status::wind_parameter_invalid);
  const auto no_direction = HalfSineGust<S>::make(S(12), S(4), S(10), Vector3<S>::Zero());
  EXPECT_EQ(gusty.init(ref.params, ref.table, ref.initial, S(0.01), no_direction),
            Status::wind_parameter_invalid);
  Simulator<S, SteadyWind<S>> steady;
  SteadyWind<S> w;
  w.velocity_earth_m_s(0) = std::numeric_limits<S>::infinity();
  EXPECT_EQ(steady.init(ref.params, ref.table, ref.initial, S(0.01), w),
            Status::wind_parameter_invalid);
}

TYPED_TEST(FaultsTest, SetStateRestartsTheHistoryAndRejectsBadStates) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  for (int i = 0; i < 10; ++i)
    ASSERT_TRUE(sim.step().ok());
  EXPECT_FALSE(sim.in_startup());
  StateVector<S> y = sim.state();
  const StateVector<S> kept = y;
  y(state::w) = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(sim.set_state(y), Status::initial_state_not_finite);
  expect_same<S>(sim.state(), kept);
  EXPECT_FALSE(sim.in_startup());  // a refused state changes nothing
  y = kept;
  y(state::theta) = -kPi<S> / 2;
  EXPECT_EQ(sim.set_state(y), Status::euler_singularity);
  y = kept;
  y(state::u) += S(1);
  EXPECT_EQ(sim.set_state(y), Status::ok);
  EXPECT_TRUE(sim.in_startup());
  const S t = sim.time_s();
  for (int i = 0; i < 3; ++i)
    EXPECT_NE(sim.step().flags & step_flag::startup, 0u);
  EXPECT_EQ(sim.step().flags & step_flag::startup, 0u);
  EXPECT_GT(d(sim.time_s()), d(t));
  // reset() goes back to the initial state and time.
  EXPECT_EQ(sim.reset(), Status::ok);
  EXPECT_EQ(d(sim.time_s()), 0.0);
  expect_same<S>(sim.state(), ref.initial.to_vector());
}

TYPED_TEST(FaultsTest, ResetReproducesTheRunExactly) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  for (int i = 0; i < 500; ++i)
    ASSERT_TRUE(sim.step().ok());
  const StateVector<S> first = sim.state();
  ASSERT_EQ(sim.reset(), Status::ok);
  for (int i = 0; i < 500; ++i)
    ASSERT_TRUE(sim.step().ok());
  expect_same<S>(sim.state(), first);  // deterministic: same inputs, same bits
}

// A source that samples once per step (zero-order hold) and can ask for a
// restart of the history, as a sensor adapter will.
template <typename S>
struct HeldWind {
  int begin_calls = 0;
  int evaluations_since_begin = 0;
  bool jump_next = false;
  S held = 0;
  mutable int evaluations = 0;
  std::uint32_t begin_step(S t, S /*h*/, const WindStepContext<S>& /*context*/) {
    ++begin_calls;
    held = t < S(0.5) ? S(0) : S(3);
    const bool jump = jump_next;
    jump_next = false;
    return jump ? step_flag::wind_discontinuity : 0u;
  }
  void end_step(bool /*step_succeeded*/) {}  // its state is the test's record of the calls
  Vector3<S> operator()(S /*t*/, const Vector3<S>& /*x*/) const {
    ++evaluations;
    return Vector3<S>(held, 0, 0);
  }
};

TYPED_TEST(FaultsTest, WindHookIsCalledOncePerStepAndCanRestartTheHistory) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S, HeldWind<S>> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  for (int i = 0; i < 20; ++i)
    ASSERT_TRUE(sim.step().ok());
  EXPECT_EQ(sim.wind().begin_calls, 20);
  sim.wind().jump_next = true;
  const StepResult<S> r = sim.step();
  ASSERT_TRUE(r.ok());
  EXPECT_NE(r.flags & step_flag::wind_discontinuity, 0u);
  EXPECT_NE(r.flags & step_flag::history_restarted, 0u);
  EXPECT_NE(r.flags & step_flag::startup, 0u);
  EXPECT_EQ(sim.wind().begin_calls, 21);
}

TYPED_TEST(FaultsTest, LeavingTheTableIsFlaggedNotFatal) {
  using S = TypeParam;
  auto ref = load_reference<S>("flat-circular-still-air.json");
  ref.initial.w_m_s = S(-5);  // moving backwards along the axis: alpha = 180 deg
  ref.initial.u_m_s = S(1);
  ref.initial.theta_rad = 0;
  Simulator<S> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  EXPECT_GT(d(sim.outputs().air.alpha_c_rad), kPi<double> / 2);
  const StepResult<S> r = sim.step();
  EXPECT_TRUE(r.ok());
  EXPECT_NE(r.flags & step_flag::table_range_left, 0u);
  // In the normal descent it is never set.
  const auto normal = load_reference<S>("flat-circular-still-air.json");
  ASSERT_EQ(sim.init(normal.params, normal.table, normal.initial, S(0.01)), Status::ok);
  for (int i = 0; i < 1000; ++i)
    EXPECT_EQ(sim.step().flags & step_flag::table_range_left, 0u);
}

}  // namespace
}  // namespace chutedyn::test
