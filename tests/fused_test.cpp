// mul_add (fused.hpp) fuses exactly when kFusedMultiplyAdd says so. This
// file is in both test programs: chutedyn_tests (the build's choice, unfused
// on the default x86-64 host) and chutedyn_fused_tests (built with
// CHUTEDYN_FUSED_MULTIPLY_ADD=1, with the trigonometry, free-fall,
// integrator, force and conservation tests, so the physics is checked with
// the arithmetic the Cortex-M targets use).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "chutedyn/detail/fused.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename S>
class FusedTest : public ::testing::Test {};
TYPED_TEST_SUITE(FusedTest, Scalars, );

// a = 1 + eps: a a = 1 + 2 eps + eps^2 exactly. Rounded, the product is
// 1 + 2 eps and subtracting that leaves 0; fused, eps^2 remains.
TYPED_TEST(FusedTest, FusesExactlyWhenItSaysSo) {
  using S = TypeParam;
  volatile S eps = std::numeric_limits<S>::epsilon();  // not folded at compile time
  const S a = S(1) + eps;
  const S r = mul_add(a, a, -(S(1) + S(2) * eps));
  if (kFusedMultiplyAdd<S>) {
    EXPECT_EQ(r, eps * eps);
  } else {
    EXPECT_EQ(r, S(0));
  }
#if CHUTEDYN_FUSED_MULTIPLY_ADD == 1
  EXPECT_TRUE(kFusedMultiplyAdd<S>);
#elif CHUTEDYN_FUSED_MULTIPLY_ADD == 0
  EXPECT_FALSE(kFusedMultiplyAdd<S>);
#endif
}

// Unfused, mul_add is the product and the sum as written: the same bits as
// the expression (what keeps the host's results those of before mul_add).
TYPED_TEST(FusedTest, UnfusedIsTheExpressionAsWritten) {
  using S = TypeParam;
  if (kFusedMultiplyAdd<S>) GTEST_SKIP() << "this build fuses";
  for (int i = 1; i < 1000; ++i) {
    volatile S a = S(1) / static_cast<S>(i), b = static_cast<S>(i) / S(7), c = S(-0.3);
    const S expected = a * b + c;
    EXPECT_EQ(mul_add(S(a), S(b), S(c)), expected) << i;
  }
}

}  // namespace
}  // namespace chutedyn::test
