// The small eigen-solver (eigen_small.hpp) against matrices whose
// eigenvalues are known by construction, against the trace identities of
// general matrices (sum_i lambda_i^k = tr(A^k) for k = 1..8, which fix the
// characteristic polynomial and so the whole spectrum with its
// multiplicities), and by the residual |A x - lambda x| of every
// eigenvector. Eigen's EigenSolver is not the reference: instantiating it
// for a fixed 8 x 8 matrix costs 30 s of compile time per scalar, and the
// identities are exact where it is only another approximation.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <complex>
#include <vector>

#include "chutedyn/analysis/eigen_small.hpp"
#include "chutedyn/math/random.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename S>
using Mat8 = Eigen::Matrix<S, 8, 8>;

template <typename S>
Mat8<S> random_matrix(std::uint64_t seed) {
  Xoshiro128StarStar g;
  g.seed_with(seed);
  Mat8<S> m;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      m(i, j) = S(2) * uniform01<S>(g) - S(1);
  return m;
}

// Sorted by real part, then imaginary part, for comparing two lists.
template <typename S>
std::vector<std::complex<double>> sorted(const std::complex<S>* v, int n) {
  std::vector<std::complex<double>> out;
  for (int i = 0; i < n; ++i)
    out.emplace_back(static_cast<double>(v[i].real()), static_cast<double>(v[i].imag()));
  std::sort(out.begin(), out.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return out;
}

template <typename S>
double relative_residual(const Mat8<S>& a, const SmallEigen<S, 8>& e, int k) {
  using C = std::complex<S>;
  const Eigen::Matrix<C, 8, 1> x = e.vectors.col(k);
  const Eigen::Matrix<C, 8, 1> r = a.template cast<C>() * x - e.values[k] * x;
  return static_cast<double>(r.norm() / (a.norm() * x.norm()));
}

template <typename T>
class SmallEigenTest : public ::testing::Test {};
TYPED_TEST_SUITE(SmallEigenTest, Scalars, );

// P diag(blocks) P^-1 with blocks [a b; -b a] (eigenvalues a +- ib) and two
// real values: the spectrum is known exactly; P is random and well
// conditioned (identity plus a small random part).
TYPED_TEST(SmallEigenTest, KnownSpectrumThroughASimilarity) {
  using S = TypeParam;
  const double tol = is_float<S> ? 2e-4 : 1e-11;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Mat8<S> d = Mat8<S>::Zero();
    const S pairs[3][2] = {{S(-0.13), S(1.7)}, {S(0.04), S(1.4)}, {S(-2), S(0.3)}};
    for (int k = 0; k < 3; ++k) {
      d(2 * k, 2 * k) = d(2 * k + 1, 2 * k + 1) = pairs[k][0];
      d(2 * k, 2 * k + 1) = pairs[k][1];
      d(2 * k + 1, 2 * k) = -pairs[k][1];
    }
    d(6, 6) = S(-0.69);
    d(7, 7) = S(0);
    const Mat8<S> p = Mat8<S>::Identity() + S(0.3) * random_matrix<S>(seed);
    const Mat8<S> a = p * d * p.inverse();
    SmallEigen<S, 8> e;
    ASSERT_EQ(small_eigen(a, e), Status::ok);
    const std::complex<S> expected[8] = {{pairs[0][0], pairs[0][1]}, {pairs[0][0], -pairs[0][1]},
                                         {pairs[1][0], pairs[1][1]}, {pairs[1][0], -pairs[1][1]},
                                         {pairs[2][0], pairs[2][1]}, {pairs[2][0], -pairs[2][1]},
                                         {S(-0.69), S(0)},           {S(0), S(0)}};
    const auto got = sorted(e.values, 8), want = sorted(expected, 8);
    for (int i = 0; i < 8; ++i) {
      EXPECT_NEAR(got[static_cast<size_t>(i)].real(), want[static_cast<size_t>(i)].real(), tol)
          << seed << " " << i;
      EXPECT_NEAR(got[static_cast<size_t>(i)].imag(), want[static_cast<size_t>(i)].imag(), tol)
          << seed << " " << i;
    }
    for (int k = 0; k < 8; ++k)
      EXPECT_LT(relative_residual(a, e, k), 20 * tol) << seed << " " << k;
  }
}

// The largest |sum_i lambda_i^k - tr(A^k)| over k = 1..8, each relative to
// 1 + sum_i |lambda_i|^k (the size of the terms summed), in double from the
// scalar's own matrix.
template <typename S>
double power_sum_mismatch(const Mat8<S>& a, const SmallEigen<S, 8>& e) {
  using C = std::complex<double>;
  const Eigen::Matrix<double, 8, 8> ad = a.template cast<double>();
  Eigen::Matrix<double, 8, 8> a_k = ad;
  C lambda[8], lambda_k[8];
  for (int i = 0; i < 8; ++i)
    lambda[i] = lambda_k[i] =
        C(static_cast<double>(e.values[i].real()), static_cast<double>(e.values[i].imag()));
  double worst = 0;
  for (int k = 1; k <= 8; ++k) {
    C sum = 0;
    double size = 1;
    for (int i = 0; i < 8; ++i) {
      sum += lambda_k[i];
      size += std::abs(lambda_k[i]);
      lambda_k[i] *= lambda[i];
    }
    worst = std::max(worst, std::abs(sum - a_k.trace()) / size);
    a_k = a_k * ad;
  }
  return worst;
}

// General random matrices: the trace identities, exact conjugate pairs, real
// eigenvalues exactly real, small residuals.
TYPED_TEST(SmallEigenTest, SatisfiesTheTraceIdentitiesOnRandomMatrices) {
  using S = TypeParam;
  const double tol = is_float<S> ? 1e-4 : 1e-12;
  for (std::uint64_t seed = 100; seed < 200; ++seed) {
    const Mat8<S> a = random_matrix<S>(seed);
    SmallEigen<S, 8> e;
    ASSERT_EQ(small_eigen(a, e), Status::ok) << seed;
    EXPECT_LT(power_sum_mismatch(a, e), tol) << seed;
    for (int i = 0; i < 8; ++i) {
      if (e.values[i].imag() == S(0)) continue;
      int conjugates = 0;
      for (int j = 0; j < 8; ++j)
        conjugates += e.values[j] == std::conj(e.values[i]) ? 1 : 0;
      EXPECT_EQ(conjugates, 1) << seed << " " << i;
    }
    for (int k = 0; k < 8; ++k)
      EXPECT_LT(relative_residual(a, e, k), 10 * tol) << seed << " " << k;
  }
}

// The identities are a real check: one eigenvalue moved by ten times the
// tolerance of its size (1e-3 in float, 1e-11 in double) fails them.
TYPED_TEST(SmallEigenTest, TraceIdentitiesSeeAMovedEigenvalue) {
  using S = TypeParam;
  const double tol = is_float<S> ? 1e-4 : 1e-12;
  const Mat8<S> a = random_matrix<S>(100);
  SmallEigen<S, 8> e;
  ASSERT_EQ(small_eigen(a, e), Status::ok);
  ASSERT_LT(power_sum_mismatch(a, e), tol);
  e.values[0] *= S(1) + S(10) * S(tol);
  EXPECT_GT(power_sum_mismatch(a, e), tol);
}

// Repeated eigenvalues with a full eigenspace (the axisymmetric canopy's
// pairs), a zero matrix, and a defective (Jordan) block.
TYPED_TEST(SmallEigenTest, RepeatedAndZeroEigenvalues) {
  using S = TypeParam;
  Mat8<S> a = Mat8<S>::Zero();
  SmallEigen<S, 8> e;
  ASSERT_EQ(small_eigen(a, e), Status::ok);
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(e.values[i], std::complex<S>(0));
  a.diagonal() << S(-1), S(-1), S(2), S(2), S(2), S(3), S(-0.5), S(-0.5);
  ASSERT_EQ(small_eigen(a, e), Status::ok);
  const auto got = sorted(e.values, 8);
  const double want[8] = {-1, -1, -0.5, -0.5, 2, 2, 2, 3};
  for (int i = 0; i < 8; ++i)
    EXPECT_NEAR(got[static_cast<size_t>(i)].real(), want[static_cast<size_t>(i)], 1e-6);
  for (int k = 0; k < 8; ++k)
    EXPECT_LT(relative_residual(a, e, k), 1e-6) << k;
  a.setZero();  // a Jordan block: eigenvalue 1, one eigenvector e1
  a.diagonal().setConstant(S(1));
  a(0, 1) = S(1);
  ASSERT_EQ(small_eigen(a, e), Status::ok);
  for (int i = 0; i < 8; ++i)
    EXPECT_NEAR(static_cast<double>(std::abs(e.values[i] - std::complex<S>(1))), 0.0,
                is_float<S> ? 1e-3 : 1e-7);
}

TYPED_TEST(SmallEigenTest, NotFiniteIsRefused) {
  using S = TypeParam;
  Mat8<S> a = Mat8<S>::Identity();
  a(3, 4) = std::numeric_limits<S>::quiet_NaN();
  SmallEigen<S, 8> e;
  EXPECT_EQ(small_eigen(a, e), Status::eigenvalues_not_converged);
  a(3, 4) = std::numeric_limits<S>::infinity();
  EXPECT_EQ(small_eigen(a, e), Status::eigenvalues_not_converged);
}

}  // namespace
}  // namespace chutedyn::test
