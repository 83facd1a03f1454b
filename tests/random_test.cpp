// The project's random numbers and the deterministic exp/log/sincos they use.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "chutedyn/math/random.hpp"
#include "determinism_golden.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

TEST(RandomTest, SplitMix64MatchesThePublishedSequence) {
  // Rosetta Code, "Pseudo-random numbers/Splitmix64": seed 1234567.
  SplitMix64 g{1234567};
  EXPECT_EQ(g.next(), 6457827717110365317ull);
  EXPECT_EQ(g.next(), 3203168211198807973ull);
  EXPECT_EQ(g.next(), 9817491932198370423ull);
  EXPECT_EQ(g.next(), 4593380528125082431ull);
  EXPECT_EQ(g.next(), 16408922859458223821ull);
}

// xoshiro128** written out from the authors' reference C code, step by step,
// as an independent check of the class's shifts and rotations.
TEST(RandomTest, Xoshiro128StarStarMatchesTheReferenceAlgorithm) {
  SplitMix64 sm{42};
  const std::uint64_t a = sm.next(), b = sm.next();
  std::uint32_t s[4] = {static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(a >> 32),
                        static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(b >> 32)};
  const auto rotl = [](std::uint32_t x, int k) { return (x << k) | (x >> (32 - k)); };
  Xoshiro128StarStar g(42);
  for (int i = 0; i < 1000; ++i) {
    const std::uint32_t expected = rotl(s[1] * 5, 7) * 9;
    const std::uint32_t t = s[1] << 9;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 11);
    ASSERT_EQ(g.next(), expected) << "output " << i;
  }
}

// "A seed gives the same sequence on every platform": the recorded bits of
// tests/determinism_golden.hpp, which the emulated Cortex-M targets must
// reproduce too (tests/target).
TEST(RandomTest, SeedsGiveTheRecordedSequenceAndTurbulence) {
  EXPECT_TRUE(golden::xoshiro_matches_recording());
  EXPECT_TRUE(golden::dryden_matches_recording<float>());
  EXPECT_TRUE(golden::dryden_matches_recording<double>());
  Xoshiro128StarStar other(2);
  EXPECT_NE(other.next(), golden::kXoshiroSeed1[0]);
}

template <typename Scalar>
class DeterministicMathTest : public ::testing::Test {};
TYPED_TEST_SUITE(DeterministicMathTest, Scalars, );

// Within a few units in the last place of the C library (which is itself
// within 1 ulp): 4 eps relative, plus an absolute eps near sin/cos zeros.
TYPED_TEST(DeterministicMathTest, AgreesWithTheCLibrary) {
  using S = TypeParam;
  const double eps = static_cast<double>(std::numeric_limits<S>::epsilon());
  double worst_log = 0, worst_exp = 0, worst_trig = 0;
  for (int i = 1; i <= 20000; ++i) {
    const S x = static_cast<S>(std::pow(10.0, -30.0 + 60.0 * i / 20000.0));
    const double l = std::log(static_cast<double>(x));
    worst_log = std::max(worst_log, std::abs(d(det::log(x)) - l) / std::max(std::abs(l), 1.0));
    const S e = static_cast<S>(-60.0 + 120.0 * i / 20000.0);
    const double ex = std::exp(static_cast<double>(e));
    worst_exp = std::max(worst_exp, std::abs(d(det::exp(e)) - ex) / ex);
    const S u = static_cast<S>(i / 20000.0 - 1e-7);
    S s = 0, c = 0;
    det::sincos_turn(u, s, c);
    const double a = 2 * kPi<double> * static_cast<double>(u);
    worst_trig = std::max({worst_trig, std::abs(d(s) - std::sin(a)), std::abs(d(c) - std::cos(a))});
  }
  EXPECT_LT(worst_log, 4 * eps);
  EXPECT_LT(worst_exp, 4 * eps);
  EXPECT_LT(worst_trig, 4 * eps);
  this->RecordProperty("worst_log_relative_in_eps", std::to_string(worst_log / eps));
  this->RecordProperty("worst_exp_relative_in_eps", std::to_string(worst_exp / eps));
  EXPECT_EQ(d(det::log(S(1))), 0.0);
  EXPECT_EQ(d(det::exp(S(0))), 1.0);
}

// Moments of 10^6 normal variates against N(0, 1). Standard errors for
// n = 10^6: mean 1e-3, variance sqrt(2/n) = 1.4e-3, kurtosis sqrt(24/n) =
// 4.9e-3, P(|z| > 2) = 0.0455 has sqrt(p(1-p)/n) = 2.1e-4. The tolerances
// are about 4 standard errors; the sequence is fixed by the seed, so the
// test is deterministic.
TYPED_TEST(DeterministicMathTest, NormalVariatesHaveTheNormalMoments) {
  using S = TypeParam;
  Xoshiro128StarStar g(2026);
  const int n = 1000000;
  double sum = 0, sum2 = 0, sum4 = 0, beyond2 = 0, sum_uniform = 0;
  for (int i = 0; i < n / 2; ++i) {
    S z[2];
    normal_pair(g, z[0], z[1]);
    for (S zi : z) {
      const double x = d(zi);
      ASSERT_TRUE(std::isfinite(x));
      sum += x;
      sum2 += x * x;
      sum4 += x * x * x * x;
      beyond2 += std::abs(x) > 2 ? 1 : 0;
    }
    sum_uniform += d(uniform01<S>(g));
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 4e-3);
  EXPECT_NEAR(var, 1.0, 6e-3);
  EXPECT_NEAR(sum4 / n / (var * var), 3.0, 0.02);
  EXPECT_NEAR(beyond2 / n, 0.0455, 9e-4);
  EXPECT_NEAR(sum_uniform / (n / 2), 0.5, 2e-3);  // sd of the mean: 0.29 / sqrt(5e5)
}

}  // namespace
}  // namespace chutedyn::test
