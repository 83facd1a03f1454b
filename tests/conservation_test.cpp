// Torque-free, force-free rotation (vacuum, no gravity) with I1 = I2 != I3:
// kinetic energy, the magnitude of the angular momentum, and its direction
// in Earth axes are invariants of the exact motion.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename Scalar>
class ConservationTest : public ::testing::Test {};
TYPED_TEST_SUITE(ConservationTest, Scalars, );

TYPED_TEST(ConservationTest, EnergyAndAngularMomentumAreConserved) {
  using S = TypeParam;
  Parameters<S> p = plain_parameters<S>();
  p.environment.air_density_kg_m3 = 0;
  p.environment.gravity_m_s2 = 0;
  Simulator<S> sim;
  // Spin about the symmetry axis with a small transverse rate (nutation), and
  // the velocity of C that puts the mass centre at rest (zero linear
  // momentum), so the angular momentum about C is that about the mass centre.
  const double A3 = 450, M1 = 108, P = 0.005, Q = -0.003, R = 2.0;
  InitialState<S> x0;
  x0.p_rad_s = static_cast<S>(P);
  x0.q_rad_s = static_cast<S>(Q);
  x0.r_rad_s = static_cast<S>(R);
  x0.u_m_s = static_cast<S>(-A3 * Q / M1);
  x0.v_m_s = static_cast<S>(A3 * P / M1);
  ASSERT_EQ(sim.init(p, plain_table<S>(), x0, S(0.01)), Status::ok);
  const MassProperties<S> m = mass_properties_of(p);
  ASSERT_NE(d(m.I1), d(m.I3));
  const Matrix6<double> mass = m.mass_matrix.template cast<double>();
  struct Invariants {
    double energy;
    Vector3<double> h_earth;
  };
  const auto invariants = [&](const StateVector<S>& y) {
    const Vector6<double> v = y.template head<6>().template cast<double>();
    const Vector6<double> momentum = mass * v;  // (p, h): dT/dv, dT/domega
    const auto e =
        EulerTrig<double>::from_angles(d(y(state::theta)), d(y(state::phi)), d(y(state::psi)));
    return Invariants{0.5 * v.dot(momentum), body_to_earth(e) * momentum.template tail<3>()};
  };
  const Invariants start = invariants(sim.state());
  double energy_drift = 0, h_drift = 0, h_norm_drift = 0, p_transverse_max = 0;
  for (int n = 1; n <= 20000; ++n) {  // 200 s, ~60 precession periods
    ASSERT_TRUE(sim.step().ok()) << n;
    const Invariants now = invariants(sim.state());
    energy_drift = std::max(energy_drift, std::abs(now.energy - start.energy) / start.energy);
    h_drift = std::max(h_drift, (now.h_earth - start.h_earth).norm() / start.h_earth.norm());
    h_norm_drift = std::max(
        h_norm_drift, std::abs(now.h_earth.norm() - start.h_earth.norm()) / start.h_earth.norm());
    p_transverse_max = std::max(p_transverse_max, std::abs(d(sim.state()(state::p))));
  }
  // The motion is not trivial: the transverse rate precesses through P and Q.
  EXPECT_GT(p_transverse_max, 0.005);
  // Double: 4th-order truncation, ~C h^4 per unit time; float: rounding of
  // 2e4 steps, random-walk ~ sqrt(2e4) * 6e-8 ~ 1e-5 with margin.
  const double tol = is_float<S> ? 1e-4 : 1e-8;
  EXPECT_LT(energy_drift, tol);
  EXPECT_LT(h_norm_drift, tol);
  EXPECT_LT(h_drift, tol * 10);  // includes the integrated attitude
}

}  // namespace
}  // namespace chutedyn::test
