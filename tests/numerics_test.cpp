// The two numerical traps of long float runs: subnormal numbers in a long
// symmetric descent, and the loss of increments far from the origin.
#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename Scalar>
class NumericsTest : public ::testing::Test {};
TYPED_TEST_SUITE(NumericsTest, Scalars, );

// FE_UNDERFLOW is raised (IEEE 754) whenever an operation's result is tiny
// (subnormal or zero from a non-zero exact value) and inexact: exactly the
// operations that are slow on x86.
struct UnderflowProbe {
  UnderflowProbe() { std::feclearexcept(FE_ALL_EXCEPT); }
  bool raised() const { return std::fetestexcept(FE_UNDERFLOW) != 0; }
};

TYPED_TEST(NumericsTest, ProbeDetectsASubnormalResult) {
  using S = TypeParam;
  volatile S tiny = std::numeric_limits<S>::min();
  UnderflowProbe probe;
  volatile S r = tiny * S(0.3);  // subnormal, inexact
  (void)r;
  EXPECT_TRUE(probe.raised());
}

TYPED_TEST(NumericsTest, TinyLateralInputsDoNotProduceSubnormals) {
  using S = TypeParam;
  const auto ref = load_reference<S>("aeroconical-still-air.json");
  Model<S> model;
  ASSERT_EQ(model.init(ref.params, ref.table), Status::ok);
  // Lateral states whose squares are subnormal: 1e-20^2 = 1e-40 (float),
  // 1e-160^2 = 1e-320 (double). Read as zero by the model.
  const S tiny = is_float<S> ? S(1e-20) : S(1e-160);
  StateVector<S> y = StateVector<S>::Zero();
  y(state::u) = tiny;
  y(state::v) = -tiny;
  y(state::w) = S(7);
  y(state::p) = tiny;
  y(state::q) = tiny;
  y(state::theta) = tiny;
  y(state::phi) = -tiny;
  y(state::x1) = tiny;
  StateVector<S> f;
  Diagnostics<S> diag;
  StillAir<S> air;
  UnderflowProbe probe;
  model.derivatives(S(0), y, air, f, diag);
  EXPECT_FALSE(probe.raised());
  EXPECT_EQ(d(f(state::u)), 0.0);
  EXPECT_EQ(d(diag.alpha_c_rad), 0.0);
}

TYPED_TEST(NumericsTest, LongSymmetricDecayStaysFreeOfSubnormals) {
  using S = TypeParam;
  // The stable canopy's swing decays by ~10x every 10 s. Without the input
  // flush the lateral states would reach float's 1e-19 (squares subnormal)
  // after ~400 s and double's 1e-154 after ~1600 s; run past both.
  auto ref = load_reference<S>("aeroconical-still-air.json");
  ref.initial.theta_rad = deg_to_rad(S(5));
  ref.initial.phi_rad = deg_to_rad(S(3));
  Simulator<S> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  const int steps = is_float<S> ? 60000 : 200000;
  int underflowing_steps = 0;
  for (int n = 0; n < steps; ++n) {
    UnderflowProbe probe;
    ASSERT_TRUE(sim.step().ok()) << n;
    underflowing_steps += probe.raised() ? 1 : 0;
  }
  EXPECT_EQ(underflowing_steps, 0);
  // The lateral motion has died out to below the flush limit (so the run did
  // enter the regime where subnormals would appear).
  EXPECT_LT(std::abs(d(sim.state()(state::theta))), d(Numerics<S>::input_flush_limit) * 10);
  EXPECT_LT(d(sim.outputs().attitude_rad), 1e-6);
  for (int i = 0; i < kStateSize; ++i) {
    EXPECT_NE(std::fpclassify(sim.state()(i)), FP_SUBNORMAL) << i;
    EXPECT_NE(std::fpclassify(sim.error_estimate()(i)), FP_SUBNORMAL) << i;
  }
}

TEST(FarFromOriginTest, FloatPositionKeepsEveryIncrement) {
  // 3 km from the origin one float ULP is 0.24 mm; a descent at 7.5 m/s
  // moves 75 mm per 0.01 s step. Constant velocity, no forces: the exact
  // answer is a straight line.
  using S = float;
  Parameters<S> p = plain_parameters<S>();
  p.environment.air_density_kg_m3 = 0;
  p.environment.gravity_m_s2 = 0;
  InitialState<S> x0;
  x0.w_m_s = 7.5f;
  x0.z1_m = -3000.0f;  // 3 km above the origin (z1 down)
  x0.x1_m = 2500.0f;
  x0.theta_rad = 0.3f;
  Simulator<S> sim;
  ASSERT_EQ(sim.init(p, plain_table<S>(), x0, 0.01f), Status::ok);
  const int steps = 40000;  // 400 s, 3 km of travel
  float naive_z = x0.z1_m;
  const float dz = 0.01f * (7.5f * std::cos(0.3f));
  for (int n = 0; n < steps; ++n) {
    ASSERT_TRUE(sim.step().ok());
    naive_z += dz;  // what plain float accumulation does
  }
  const double t = steps * 0.01;
  const double z_exact = -3000.0 + 7.5 * std::cos(static_cast<double>(0.3f)) * t;
  const double x_exact = 2500.0 + 7.5 * std::sin(static_cast<double>(0.3f)) * t;
  const double err_z = std::abs(static_cast<double>(sim.state()(state::z1)) - z_exact);
  const double err_x = std::abs(static_cast<double>(sim.state()(state::x1)) - x_exact);
  const double err_naive = std::abs(static_cast<double>(naive_z) - z_exact);
  // The scenario does lose increments when summed plainly...
  RecordProperty("compensated_error_z_m", std::to_string(err_z));
  RecordProperty("plain_float_error_z_m", std::to_string(err_naive));
  EXPECT_GT(err_naive, 0.5);  // measured 1.4 m
  // ...while the compensated state is within a few ULP of the exact value
  // (1 ULP is 0.24 mm at 3 km).
  EXPECT_LT(err_z, 1e-3) << "naive float error " << err_naive;
  EXPECT_LT(err_x, 1e-3);
}

}  // namespace
}  // namespace chutedyn::test
