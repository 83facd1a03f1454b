// The right-hand side's incidence angle and sincos (trig.hpp) against the
// C library one precision up: float against double, double against x86's 80-bit long
// double. Errors in units in the last
// place of the exact value (below 2^-126 or 2^-1022 as at that limit).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

#include "chutedyn/math/trig.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename S>
class TrigTest : public ::testing::Test {};
TYPED_TEST_SUITE(TrigTest, Scalars, );

template <typename S>
long double ulp_of(long double exact) {
  const long double m =
      std::max(std::abs(exact), static_cast<long double>(std::numeric_limits<S>::min()));
  int e = 0;
  std::frexp(m, &e);  // m = f 2^e, f in [0.5, 1)
  return std::ldexp(1.0L, e - std::numeric_limits<S>::digits);
}
template <typename S>
double ulps(S got, long double exact) {
  return static_cast<double>(std::abs(static_cast<long double>(got) - exact) / ulp_of<S>(exact));
}

TYPED_TEST(TrigTest, IncidenceWithinThreeUlpOfAtan2) {
  using S = TypeParam;
  double worst = 0;
  S at_y = 0, at_x = 0;
  for (int i = 0; i <= 400; ++i) {
    for (int j = -400; j <= 400; ++j) {
      // Magnitudes from 1e-6 to 1e3 in both, and exact zeros.
      const S y = i == 0 ? S(0) : static_cast<S>(std::pow(10.0, -6.0 + 9.0 * i / 400.0));
      const S x = j == 0 ? S(0)
                         : static_cast<S>((j < 0 ? -1.0 : 1.0) *
                                          std::pow(10.0, -6.0 + 9.0 * std::abs(j) / 400.0));
      const S got = trig::incidence(y, x);
      const long double exact =
          std::atan2(static_cast<long double>(y), static_cast<long double>(x));
      const double e = ulps(got, exact);
      if (e > worst) worst = e, at_y = y, at_x = x;
    }
  }
  this->RecordProperty("worst_incidence_ulp", std::to_string(worst));
  EXPECT_LE(worst, 3.0) << "at y " << at_y << " x " << at_x;
  EXPECT_EQ(trig::incidence(S(0), S(0)), S(0));
  EXPECT_EQ(trig::incidence(S(0), S(-2)), static_cast<S>(3.14159265358979323846));
  EXPECT_EQ(trig::incidence(S(3), S(0)), static_cast<S>(1.57079632679489661923));
  EXPECT_EQ(trig::incidence(S(5), S(5)), static_cast<S>(0.785398163397448309616));
}

// Within pi/4 of zero the error is relative, in ulp of the exact value: the
// table entry's rounding, the series' and the sums'. The worst case is
// where the result is well below the entry it starts from (x between pi/64
// and pi/32, the entry of pi/32 taken down by the correction): the entry's
// half ulp is a whole one of the result. Beyond pi/4 the reduction's
// rounding (about k 2^-48 float, k 2^-86 double in r) adds an absolute
// error, so it is measured in units of epsilon (the ulp of 1): what a
// product with an O(1) factor sees.
TYPED_TEST(TrigTest, SincosWithinTwoAndAFifthUlpOfTheCLibrary) {
  using S = TypeParam;
  double worst_near = 0, worst_far = 0;
  S at_near = 0, at_far = 0;
  const auto eps = static_cast<long double>(std::numeric_limits<S>::epsilon());
  const auto check = [&](S x) {
    S s = 0, c = 0;
    trig::sincos(x, s, c);
    const auto xs = static_cast<long double>(x);
    const long double es = std::sin(xs), ec = std::cos(xs);
    if (std::abs(xs) <= 0.785398163397448309616L) {
      const double e = std::max(ulps(s, es), ulps(c, ec));
      if (e > worst_near) worst_near = e, at_near = x;
    } else {
      const double e = static_cast<double>(std::max(std::abs(static_cast<long double>(s) - es),
                                                    std::abs(static_cast<long double>(c) - ec)) /
                                           eps);
      if (e > worst_far) worst_far = e, at_far = x;
    }
  };
  for (int i = -200000; i <= 200000; ++i)  // every 0.6 mrad up to +-4 pi
    check(static_cast<S>(i * 6.2831853071795864769 / 100000.0));
  for (int i = -100000; i <= 100000; ++i)  // the whole direct range
    check(static_cast<S>(i * 0.01 * static_cast<double>(trig::sincos_direct_limit<S>) / 1000.0));
  for (int i = -2000000; i <= 2000000; ++i)  // every 0.4 urad within pi/4
    check(static_cast<S>(i * 0.785398163397448309616 / 2000000.0));
  for (int i = 1; i <= 32000; ++i) {  // next to the odd multiples of pi/64 (the entry changes)
    for (int d = -3; d <= 3; ++d) {
      const S m = static_cast<S>((2 * i - 1) * 0.0490873852123405193510);
      check(d < 0 ? std::nextafter(m, S(-1e9)) : (d > 0 ? std::nextafter(m, S(1e9)) : m));
    }
  }
  this->RecordProperty("worst_sincos_ulp_near", std::to_string(worst_near));
  this->RecordProperty("worst_sincos_eps_far", std::to_string(worst_far));
  // Measured here: 2.08 / 0.51 (float), 1.94 / 0.53 (double).
  EXPECT_LE(worst_near, 2.2) << "at x " << at_near;
  EXPECT_LE(worst_far, 1.0) << "at x " << at_far;
  // Exact where the values are exact.
  S s = 1, c = 0;
  trig::sincos(S(0), s, c);
  EXPECT_EQ(s, S(0));
  EXPECT_EQ(c, S(1));
  // Negative multiples of pi/32 reach the table's top entries.
  trig::sincos(static_cast<S>(-0.0981747704246810387019576), s, c);
  EXPECT_NEAR(s, S(-0.0980171403295606020), std::numeric_limits<S>::epsilon());
  EXPECT_NEAR(c, S(0.995184726672196886245), std::numeric_limits<S>::epsilon());
  // Beyond the direct range: the C library's values.
  const S big = trig::sincos_direct_limit<S> * S(3);
  trig::sincos(big, s, c);
  EXPECT_EQ(s, std::sin(big));
  EXPECT_EQ(c, std::cos(big));
  trig::sincos(std::numeric_limits<S>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// sincos3 (the model's three Euler angles) gives each angle sincos()'s
// bits, in the direct range and with any of the three beyond it or NaN
// (then each goes its own way, as in sincos()).
TYPED_TEST(TrigTest, SincosOfThreeAnglesIsSincosOfEach) {
  using S = TypeParam;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S big = trig::sincos_direct_limit<S> * S(3);
  int checked = 0;
  for (int i = -300; i <= 300; ++i) {
    const S a = static_cast<S>(i * 0.0137), b = static_cast<S>(i * -0.271),
            c = static_cast<S>(i * 3.9);
    const S beyond = i % 3 == 0 ? nan : big;
    for (int odd = -1; odd < 3; ++odd) {  // -1: none beyond the direct range
      const S x[3] = {odd == 0 ? beyond : a, odd == 1 ? beyond : b, odd == 2 ? beyond : c};
      S s[3] = {}, co[3] = {};
      trig::sincos3(x[0], x[1], x[2], s[0], co[0], s[1], co[1], s[2], co[2]);
      for (int k = 0; k < 3; ++k) {
        S s1 = 0, c1 = 0;
        trig::sincos(x[k], s1, c1);
        EXPECT_TRUE(same_bits(s[k], s1) && same_bits(co[k], c1)) << i << " " << odd << " " << k;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 601 * 4 * 3);
}

// Every entry of the table sincos() reduces to (sincos_table.hpp) is the
// exact value rounded to nearest: within half an ulp of long double's sin
// and cos of j pi/32 (their own error is 2^-64 relative), zeros exact.
TYPED_TEST(TrigTest, TableEntriesAreCorrectlyRounded) {
  using S = TypeParam;
  const long double pi = 3.141592653589793238462643383279502884L;
  for (int j = 0; j < 64; ++j) {
    const long double a = pi * j / 32;
    const long double es = std::sin(a), ec = std::cos(a);
    const S s = trig::detail::SincosTable<S>::value[j][0];
    const S c = trig::detail::SincosTable<S>::value[j][1];
    if (j % 32 == 0)
      EXPECT_EQ(s, S(0)) << j;
    else
      EXPECT_LE(ulps(s, es), 0.5001) << j;
    if (j % 32 == 16)
      EXPECT_EQ(c, S(0)) << j;
    else
      EXPECT_LE(ulps(c, ec), 0.5001) << j;
  }
}

}  // namespace
}  // namespace chutedyn::test
