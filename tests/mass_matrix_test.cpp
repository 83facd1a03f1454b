// Mass properties (MODEL.md section 2) and the equations of motion, eq. (1):
// the derivatives must satisfy the six equations as written, and agree with
// a direct 6x6 solve.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename Scalar>
class MassMatrixTest : public ::testing::Test {};
TYPED_TEST_SUITE(MassMatrixTest, Scalars, );

TYPED_TEST(MassMatrixTest, EffectiveMassesFollowTheFormulas) {
  using S = TypeParam;
  const Parameters<S> p = plain_parameters<S>();
  MassProperties<S> m;
  ASSERT_EQ(m.compute(p), Status::ok);
  // By hand, in double, from MODEL.md section 2 with the rounded Lamb values
  // k1 = 0.309586, k3 = 1.115060, k1' = 0.338578 for beta = 0.5.
  const double rho = 1.225, a = 4.9776 / 2, c = 0.5 * a, pi = kPi<double>;
  const double me = rho * 4.0 / 3.0 * pi * a * a * c;
  const double ie_eq = me * (a * a + c * c) / 5, ie_ax = 2 * me * a * a / 5;
  const double M1 = 108 + 1.309586 * me, M3 = 108 + 2.115060 * me;
  const double I1 = 12 + 8 + 100 * 4.5 * 4.5 + 1.338578 * ie_eq, I3 = 20 + 2 + ie_ax;
  const double tol = is_float<S> ? 1e-5 : 1e-6;  // the rounding of the k's above
  EXPECT_NEAR(d(m.included_mass_kg), me, tol * me);
  EXPECT_NEAR(d(m.M1), M1, tol * M1);
  EXPECT_NEAR(d(m.M2), M1, tol * M1);
  EXPECT_NEAR(d(m.M3), M3, tol * M3);
  EXPECT_NEAR(d(m.I1), I1, tol * I1);
  EXPECT_NEAR(d(m.I2), I1, tol * I1);
  EXPECT_NEAR(d(m.I3), I3, tol * I3);
  EXPECT_NEAR(d(m.A3), 450.0, 1e-4);
  // The user override replaces Lamb's values.
  Parameters<S> q = p;
  q.canopy.override_apparent_mass = true;
  q.canopy.apparent_mass = {S(0.5), S(0.5), S(0), S(0)};
  ASSERT_EQ(m.compute(q), Status::ok);
  EXPECT_NEAR(d(m.M1), 108 + 1.5 * me, tol * M1);
  EXPECT_NEAR(d(m.I3), I3, tol * I3);
}

// A state with every velocity and rate non-zero, tilted, in a steady wind,
// so that every term of eq. (1) and of the forces is exercised.
template <typename S>
StateVector<S> busy_state() {
  StateVector<S> y;
  y << S(3), S(-2), S(9), S(0.4), S(-0.3), S(0.7), S(0.3), S(-0.2), S(0.5), S(10), S(-5), S(40);
  return y;
}

TYPED_TEST(MassMatrixTest, DerivativesSatisfyEquationOneAsWritten) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Model<S> model;
  ASSERT_EQ(model.init(ref.params, ref.table), Status::ok);
  SteadyWind<S> wind;
  wind.velocity_earth_m_s = Vector3<S>(S(2), S(-1), S(0.5));
  const StateVector<S> y = busy_state<S>();
  StateVector<S> f;
  Diagnostics<S> diag;
  ASSERT_EQ(model.derivatives(S(0), y, wind, f, diag) & step_flag::error_mask, 0u);
  const MassProperties<S> m = mass_properties_of(ref.params);
  const double U = d(y(0)), V = d(y(1)), W = d(y(2)), P = d(y(3)), Q = d(y(4)), R = d(y(5));
  const double dU = d(f(0)), dV = d(f(1)), dW = d(f(2)), dP = d(f(3)), dQ = d(f(4)), dR = d(f(5));
  const double M1 = d(m.M1), M2 = d(m.M2), M3 = d(m.M3), I1 = d(m.I1), I2 = d(m.I2), I3 = d(m.I3),
               A3 = d(m.A3);
  const double X = M1 * (dU - R * V + Q * W) + (R * P + dQ) * A3;
  const double Y = M2 * (dV - P * W + R * U) + (R * Q - dP) * A3;
  const double Z = M3 * (dW - Q * U + P * V) - (P * P + Q * Q) * A3;
  const double L = I1 * dP - (dV - P * W + R * U) * A3 - (I2 - I3) * Q * R;
  const double M = I2 * dQ + (dU - R * V + Q * W) * A3 + (I1 - I3) * R * P;
  const double N = I3 * dR + (I2 - I1) * P * Q;
  // Relative to the size of the terms (forces ~1e3 N, moments ~1e4 N m).
  const double tol = is_float<S> ? 2e-5 : 1e-11;
  EXPECT_NEAR(X, d(diag.force_body_n.x()), tol * 5e3);
  EXPECT_NEAR(Y, d(diag.force_body_n.y()), tol * 5e3);
  EXPECT_NEAR(Z, d(diag.force_body_n.z()), tol * 5e3);
  EXPECT_NEAR(L, d(diag.moment_body_n_m.x()), tol * 5e4);
  EXPECT_NEAR(M, d(diag.moment_body_n_m.y()), tol * 5e4);
  EXPECT_NEAR(N, d(diag.moment_body_n_m.z()), tol * 5e4);
}

TYPED_TEST(MassMatrixTest, PrecomputedInverseAgreesWithADirectSolve) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  MassProperties<S> m;
  ASSERT_EQ(m.compute(ref.params), Status::ok);
  const Eigen::Matrix<double, 6, 6> A = m.mass_matrix.template cast<double>();
  Eigen::Matrix<double, 6, 1> b;
  b << 120.0, -80.0, -950.0, 300.0, -2200.0, 15.0;
  const Eigen::Matrix<double, 6, 1> direct = A.fullPivLu().solve(b);
  const Eigen::Matrix<double, 6, 1> ours =
      (m.inverse_mass_matrix * b.cast<S>()).template cast<double>();
  const double tol = is_float<S> ? 1e-5 : 1e-12;
  EXPECT_LT((ours - direct).norm(), tol * direct.norm());
  // The matrix is eq. (1)'s: symmetric, with the A3 couplings in place.
  EXPECT_EQ(d(m.mass_matrix(0, 4)), d(m.A3));
  EXPECT_EQ(d(m.mass_matrix(1, 3)), -d(m.A3));
  EXPECT_TRUE(m.mass_matrix.isApprox(m.mass_matrix.transpose()));
  // The inverse is exactly the blocks the right-hand side multiplies by:
  // every other entry is zero, and the blocks are the inverse's entries.
  const Matrix6<S>& inv = m.inverse_mass_matrix;
  int nonzero_outside = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const bool in_block = (i == j) || (i == 0 && j == 4) || (i == 4 && j == 0) ||
                            (i == 1 && j == 3) || (i == 3 && j == 1);
      if (!in_block && inv(i, j) != S(0)) ++nonzero_outside;
    }
  EXPECT_EQ(nonzero_outside, 0);
  EXPECT_EQ(m.inverse.uu, inv(0, 0));
  EXPECT_EQ(m.inverse.uq, inv(0, 4));
  EXPECT_EQ(m.inverse.qu, inv(4, 0));
  EXPECT_EQ(m.inverse.qq, inv(4, 4));
  EXPECT_EQ(m.inverse.vv, inv(1, 1));
  EXPECT_EQ(m.inverse.vp, inv(1, 3));
  EXPECT_EQ(m.inverse.pv, inv(3, 1));
  EXPECT_EQ(m.inverse.pp, inv(3, 3));
  EXPECT_EQ(m.inverse.ww, inv(2, 2));
  EXPECT_EQ(m.inverse.rr, inv(5, 5));
}

}  // namespace
}  // namespace chutedyn::test
