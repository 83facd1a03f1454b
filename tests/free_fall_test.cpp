// Analytic limits of the whole model: free fall in vacuum and terminal
// velocity in an axial descent.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename Scalar>
class FreeFallTest : public ::testing::Test {};
TYPED_TEST_SUITE(FreeFallTest, Scalars, );

TYPED_TEST(FreeFallTest, VacuumGivesTheExactParabola) {
  using S = TypeParam;
  Parameters<S> p = plain_parameters<S>();
  p.environment.air_density_kg_m3 = 0;  // no air: no aerodynamics, no apparent mass
  InitialState<S> x0;
  x0.u_m_s = S(5);
  x0.v_m_s = S(-3);
  x0.w_m_s = S(20);
  x0.theta_rad = S(0.3);
  x0.phi_rad = S(-0.2);
  x0.psi_rad = S(0.8);
  x0.x1_m = S(12);
  x0.y1_m = S(-7);
  x0.z1_m = S(-150);
  Simulator<S> sim;
  ASSERT_EQ(sim.init(p, plain_table<S>(), x0, S(0.01)), Status::ok);
  // Without rotation the body keeps its attitude; C moves with the initial
  // Earth velocity plus g t^2 / 2 downwards.
  const auto e = EulerTrig<double>::from_angles(d(x0.theta_rad), d(x0.phi_rad), d(x0.psi_rad));
  const Vector3<double> v_e =
      body_to_earth(e) * Vector3<double>(d(x0.u_m_s), d(x0.v_m_s), d(x0.w_m_s));
  const double g = 9.80665;
  double worst = 0, worst_rate = 0, worst_angle = 0;
  for (int n = 1; n <= 1000; ++n) {
    ASSERT_TRUE(sim.step().ok());
    const double t = n * 0.01;
    const auto& y = sim.state();
    const Vector3<double> expected(12 + v_e.x() * t, -7 + v_e.y() * t,
                                   -150 + v_e.z() * t + 0.5 * g * t * t);
    const Vector3<double> got(d(y(state::x1)), d(y(state::y1)), d(y(state::z1)));
    worst = std::max(worst, (got - expected).norm());
    worst_rate =
        std::max(worst_rate, y.template segment<3>(state::p).template cast<double>().norm());
    worst_angle = std::max(worst_angle, std::abs(d(y(state::theta)) - d(x0.theta_rad)));
  }
  // ABM4 and RK4 are exact for a quadratic, so only rounding remains.
  // Measured: float 2.4e-4 m, double 2.6e-13 m, with positions up to 700 m
  // (float ULP 6e-5 m). Plain float sums would drift by centimetres; this
  // holds because the state is summed with compensation.
  EXPECT_LT(worst, is_float<S> ? 1e-3 : 1e-11);
  // No torque about the mass centre, so no rotation; the mass-matrix solve
  // leaves a rounding residue in dQ (the weight's moment about C cancels the
  // A3 coupling only to rounding): measured float 6e-6 rad/s, double 9e-15.
  EXPECT_LT(worst_rate, is_float<S> ? 1e-4 : 1e-12);
  EXPECT_LT(worst_angle, is_float<S> ? 1e-4 : 1e-12);
}

// Largest distance of the mass centre from its parabola over 10 s of a
// tumbling vacuum drop with step h.
template <typename S>
double tumbling_parabola_error(double h) {
  Parameters<S> p = plain_parameters<S>();
  p.environment.air_density_kg_m3 = 0;
  InitialState<S> x0;
  x0.w_m_s = S(10);
  x0.p_rad_s = S(0.05);
  x0.q_rad_s = S(-0.08);
  x0.r_rad_s = S(1.5);
  x0.theta_rad = S(0.2);
  Simulator<S> sim;
  EXPECT_EQ(sim.init(p, plain_table<S>(), x0, static_cast<S>(h)), Status::ok);
  const double zc = 450.0 / 108.0;  // mass centre below C: A3 / (m_c + m_p)
  const auto cm_of = [&](const StateVector<S>& y) {
    const auto e =
        EulerTrig<double>::from_angles(d(y(state::theta)), d(y(state::phi)), d(y(state::psi)));
    return Vector3<double>(Vector3<double>(d(y(state::x1)), d(y(state::y1)), d(y(state::z1))) +
                           body_to_earth(e).col(2) * zc);
  };
  // Velocity of the mass centre: v_C + omega x r_cm, in Earth axes.
  const auto e0 = EulerTrig<double>::from_angles(d(x0.theta_rad), 0, 0);
  const Vector3<double> omega(d(x0.p_rad_s), d(x0.q_rad_s), d(x0.r_rad_s));
  const Vector3<double> v_cm0 =
      body_to_earth(e0) * (Vector3<double>(0, 0, 10) + omega.cross(Vector3<double>(0, 0, zc)));
  const Vector3<double> cm0 = cm_of(sim.state());
  double worst = 0;
  const int n = static_cast<int>(std::lround(10.0 / h));
  for (int i = 1; i <= n; ++i) {
    EXPECT_TRUE(sim.step().ok());
    const double t = i * h;
    const Vector3<double> expected = cm0 + v_cm0 * t + Vector3<double>(0, 0, 0.5 * 9.80665 * t * t);
    worst = std::max(worst, (cm_of(sim.state()) - expected).norm());
  }
  return worst;
}

TYPED_TEST(FreeFallTest, TumblingInVacuumTheMassCentreStillFollowsTheParabola) {
  using S = TypeParam;
  // Now the rotation is integrated: 4th-order truncation error, measured
  // 1.1e-6 m in double at h = 0.01 s (rates 1.5 rad/s, lever 4.2 m); float
  // adds the rounding of the attitude and of 500 m positions.
  const double error = tumbling_parabola_error<S>(0.01);
  EXPECT_LT(error, is_float<S> ? 2e-3 : 3e-6);
  if (!is_float<S>) {
    // And it is truncation error: halving the step cuts it about 16-fold.
    EXPECT_GT(error / tumbling_parabola_error<S>(0.005), 12.0);
  }
}

TYPED_TEST(FreeFallTest, AxialDescentReachesTheClosedFormTerminalVelocity) {
  using S = TypeParam;
  for (const char* file : {"flat-circular-still-air.json", "aeroconical-still-air.json"}) {
    auto ref = load_reference<S>(file);
    ref.initial.theta_rad = 0;  // straight down the axis
    Simulator<S> sim;
    ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
    for (int n = 0; n < 6000; ++n)
      ASSERT_TRUE(sim.step().ok());
    // Weight = canopy tangential force + payload drag, both along z:
    // m g = rho/2 W^2 (CT(0) S0 + CDp Sp), CT(0) = CD(0) since CL(0) = 0.
    const auto& c = ref.spec;
    const double s0 =
        kPi<double> * c.params.canopy.nominal_diameter_m * c.params.canopy.nominal_diameter_m / 4;
    const double ct0 = c.table[0].cd;
    const double m = c.params.canopy.mass_kg + c.params.payload.mass_kg;
    const double w_terminal = std::sqrt(
        2 * m * c.params.environment.gravity_m_s2 /
        (c.params.environment.air_density_kg_m3 *
         (ct0 * s0 + c.params.payload.drag_coefficient * c.params.payload.reference_area_m2)));
    const auto& y = sim.state();
    // Converged (time constant ~0.7 s, 60 s run): what remains is rounding.
    EXPECT_NEAR(d(y(state::w)), w_terminal, (is_float<S> ? 2e-6 : 1e-12) * w_terminal) << file;
    EXPECT_EQ(d(y(state::u)), 0.0);
    EXPECT_EQ(d(y(state::theta)), 0.0);
    EXPECT_EQ(d(sim.outputs().air.alpha_c_rad), 0.0);
    EXPECT_NEAR(d(sim.outputs().air.airspeed_c_m_s()), w_terminal,
                (is_float<S> ? 2e-6 : 1e-12) * w_terminal);
  }
}

}  // namespace
}  // namespace chutedyn::test
