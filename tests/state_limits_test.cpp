// The plausibility limits of a state and a start time (core/state_limits.hpp)
// and of a table's drag coefficient: named statuses from init(),
// set_state() and the variable-step mode, nothing changed (issue 20,
// items 9 and 13).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "chutedyn/analysis.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename S>
class StateLimitsTest : public ::testing::Test {};
TYPED_TEST_SUITE(StateLimitsTest, Scalars, );

TYPED_TEST(StateLimitsTest, AbsurdButFiniteStatesAreRefusedByName) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  // Each component at just inside its limit is taken; beyond it, refused.
  struct Component {
    int index;
    double limit;
  };
  const Component components[] = {
      {state::u, kMaxVelocity_m_s},  {state::w, kMaxVelocity_m_s}, {state::q, kMaxRate_rad_s},
      {state::theta, kMaxAngle_rad}, {state::psi, kMaxAngle_rad},  {state::x1, kMaxPosition_m},
      {state::z1, kMaxPosition_m},
  };
  for (const Component& c : components) {
    StateVector<S> y = ref.initial.to_vector();
    y(c.index) = static_cast<S>(-c.limit * 0.99);
    EXPECT_EQ(check_state(y), Status::ok) << c.index;
    y(c.index) = static_cast<S>(c.limit * 1.01);
    EXPECT_EQ(check_state(y), Status::initial_state_implausible) << c.index;
    y(c.index) = static_cast<S>(1e30);  // as a case's theta_deg of 1e300 would
    EXPECT_EQ(check_state(y), Status::initial_state_implausible) << c.index;
  }
  // Through init(), set_state() and the variable-step mode.
  auto initial = ref.initial;
  initial.theta_rad = S(1e30);
  Simulator<S> sim;
  EXPECT_EQ(sim.init(ref.params, ref.table, initial, S(0.01)), Status::initial_state_implausible);
  EXPECT_FALSE(sim.step().ok());  // not initialised
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  for (int i = 0; i < 50; ++i)
    ASSERT_TRUE(sim.step().ok());
  const StateVector<S> kept = sim.state();
  StateVector<S> absurd = kept;
  absurd(state::z1) = S(1e30);
  EXPECT_EQ(sim.set_state(absurd), Status::initial_state_implausible);
  EXPECT_EQ(std::memcmp(sim.state().data(), kept.data(), sizeof(S) * kStateSize), 0);
  EXPECT_TRUE(sim.step().ok());
  VariableStepSimulator<S> variable;
  VariableStepOptions<S> options;
  options.absolute_tolerance = S(1e-4);
  options.max_step_s = S(0.04);
  options.initial_step_s = S(0.01);
  EXPECT_EQ(variable.init(ref.params, ref.table, initial, options),
            Status::initial_state_implausible);
  EXPECT_EQ(variable.init(ref.params, ref.table, ref.initial, options), Status::ok);
}

TYPED_TEST(StateLimitsTest, AStartTimeThatWouldSwallowTheStepIsRefused) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S> sim;
  // 1e300 (as an attack gave, or 1e30 in float): the time never advanced.
  EXPECT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), StillAir<S>(), S(1e30)),
            Status::start_time_too_large);
  // The limit: the scalar's spacing at t0 at most 1/16 of the step.
  const double eps = static_cast<double>(std::numeric_limits<S>::epsilon());
  const double largest = 0.01 / 16 / eps;
  EXPECT_EQ(check_start_time(static_cast<S>(largest * 0.9), S(0.01)), Status::ok);
  EXPECT_EQ(check_start_time(static_cast<S>(-largest * 1.1), S(0.01)),
            Status::start_time_too_large);
  // In float that is 5243 s at 100 Hz; a day of time needs double.
  EXPECT_EQ(check_start_time(S(86400), S(0.01)),
            sizeof(S) == 4 ? Status::start_time_too_large : Status::ok);
  // Where it is taken, time advances by the step.
  const S t0 = static_cast<S>(largest * 0.9);
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), StillAir<S>(), t0), Status::ok);
  ASSERT_TRUE(sim.step().ok());
  EXPECT_GT(sim.time_s(), t0);
  EXPECT_NEAR(static_cast<double>(sim.time_s() - t0), 0.01, 0.01 / 8);
}

TYPED_TEST(StateLimitsTest, ANegativeDragCoefficientIsRefused) {
  using S = TypeParam;
  AeroTableData<S> t;
  ASSERT_EQ(t.add_point(S(0), S(0), S(0.8), S(0)), Status::ok);
  ASSERT_EQ(t.add_point(kPi<S> / 2, S(0.1), S(-0.2), S(0)), Status::ok);
  EXPECT_EQ(t.validate(), Status::table_drag_negative);
}

}  // namespace
}  // namespace chutedyn::test
