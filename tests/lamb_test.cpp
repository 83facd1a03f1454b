// Lamb's apparent-mass coefficients against their definition (MODEL.md
// section 2) integrated numerically, and against the known values.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "chutedyn/model/apparent_mass.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

// Integral over l in (0, inf) by Simpson's rule in s = ln(l): the integrands
// here decay like l^-5/2 and are smooth, so 40000 panels over s in [-60, 60]
// give ~1e-13 relative accuracy.
double integrate_0_inf(const std::function<double(double)>& f) {
  const double lo = -60, hi = 60;
  const int n = 40000;
  const double h = (hi - lo) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double l = std::exp(lo + i * h);
    const double w = (i == 0 || i == n) ? 1 : (i % 2 == 1 ? 4 : 2);
    sum += w * f(l) * l;
  }
  return sum * h / 3;
}

struct Quadrature {
  double k1, k3, k1p;
};

// MODEL.md's definitions, literally, with a = 1 and c = beta.
Quadrature by_quadrature(double beta) {
  const double a2 = 1, c = beta, c2 = beta * beta;
  const auto D = [&](double l) { return std::sqrt((a2 + l) * (a2 + l) * (c2 + l)); };
  const double alpha0 = a2 * c * integrate_0_inf([&](double l) { return 1 / ((a2 + l) * D(l)); });
  const double gamma0 = a2 * c * integrate_0_inf([&](double l) { return 1 / ((c2 + l) * D(l)); });
  Quadrature q;
  q.k1 = alpha0 / (2 - alpha0);
  q.k3 = gamma0 / (2 - gamma0);
  q.k1p = (a2 - c2) * (a2 - c2) * (gamma0 - alpha0) /
          ((a2 + c2) * (2 * (a2 - c2) + (a2 + c2) * (alpha0 - gamma0)));
  return q;
}

template <typename Scalar>
class LambTest : public ::testing::Test {};
TYPED_TEST_SUITE(LambTest, Scalars, );

TYPED_TEST(LambTest, SphereHasHalfItsVolumeAndNoRotationalInertia) {
  using S = TypeParam;
  const auto k = lamb_coefficients(S(1));
  // Sphere: apparent mass is half the displaced mass, and a sphere rotating
  // in a perfect fluid carries none.
  EXPECT_NEAR(d(k.k1), 0.5, 1e-6);
  EXPECT_NEAR(d(k.k3), 0.5, 1e-6);
  EXPECT_NEAR(d(k.k1p), 0.0, 1e-7);
  EXPECT_EQ(d(k.k3p), 0.0);
}

TYPED_TEST(LambTest, PaperAspectRatioGivesThePapersCoefficients) {
  using S = TypeParam;
  const auto k = lamb_coefficients(S(0.5));
  // MODEL.md: 0.310 / 1.115 / 0.339 (the paper's 0.31, 1.12, 0.34).
  EXPECT_NEAR(d(k.k1), 0.310, 5e-4);
  EXPECT_NEAR(d(k.k3), 1.115, 5e-4);
  EXPECT_NEAR(d(k.k1p), 0.339, 5e-4);
  EXPECT_EQ(d(k.k3p), 0.0);
}

TYPED_TEST(LambTest, ClosedFormMatchesTheIntegralsOverTheWholeRange) {
  using S = TypeParam;
  // Float: a few ULPs from a handful of operations, relative.
  const double tol = is_float<S> ? 2e-6 : 1e-10;
  for (double beta : {0.02, 0.1, 0.3, 0.5, 0.6, 0.7, 0.75, 0.8, 0.9, 0.95}) {
    const Quadrature q = by_quadrature(beta);
    const auto k = lamb_coefficients(static_cast<S>(beta));
    EXPECT_NEAR(d(k.k1), q.k1, tol * q.k1) << "beta " << beta;
    EXPECT_NEAR(d(k.k3), q.k3, tol * q.k3) << "beta " << beta;
    EXPECT_NEAR(d(k.k1p), q.k1p, tol * q.k1p + (is_float<S> ? 1e-7 : 1e-13)) << "beta " << beta;
  }
}

TYPED_TEST(LambTest, SeriesAndClosedFormAgreeWhereOneHandsOverToTheOther) {
  using S = TypeParam;
  // lamb_coefficients switches at e^2 = 1/2 (beta = 1/sqrt(2)); both forms
  // must give the same numbers there, and around it.
  for (double e2 : {0.3, 0.45, 0.5, 0.55}) {
    const S beta = static_cast<S>(std::sqrt(1 - e2));
    const S e2s = (S(1) - beta) * (S(1) + beta);
    const auto series = detail::lamb_series(e2s);
    const auto closed = detail::lamb_closed_form(beta);
    // Float: the closed form's k1' loses ~1 digit to cancellation here.
    const double tol = is_float<S> ? 2e-5 : 1e-12;
    EXPECT_NEAR(d(series.k1), d(closed.k1), tol * d(closed.k1)) << e2;
    EXPECT_NEAR(d(series.k3), d(closed.k3), tol * d(closed.k3)) << e2;
    EXPECT_NEAR(d(series.k1p), d(closed.k1p), tol * d(closed.k1p)) << e2;
  }
}

TYPED_TEST(LambTest, ThinDiskApproachesTheDiskApparentMass) {
  using S = TypeParam;
  // A disk of radius a moving along its axis has apparent mass 8/3 rho a^3,
  // i.e. k3 m_e -> 8/3 rho a^3 with m_e = 4/3 pi rho a^3 beta: k3 beta -> 2/pi.
  const double beta = 1e-4;
  const auto k = lamb_coefficients(static_cast<S>(beta));
  EXPECT_NEAR(d(k.k3) * beta, 2 / kPi<double>, 2e-4);
}

TYPED_TEST(LambTest, OutsideTheRangeGivesZeros) {
  using S = TypeParam;
  for (S beta : {S(0), S(-0.5), S(1.5), std::numeric_limits<S>::quiet_NaN()}) {
    const auto k = lamb_coefficients(beta);
    EXPECT_EQ(d(k.k1) + d(k.k3) + d(k.k1p), 0.0);
  }
}

}  // namespace
}  // namespace chutedyn::test
