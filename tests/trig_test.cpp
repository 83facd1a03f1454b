// The right-hand side's incidence angle (trig.hpp) against atan2 one
// precision up: float against double, double against x86's 80-bit long
// double. Errors in units in the last
// place of the exact value (below 2^-126 or 2^-1022 as at that limit).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

#include "chutedyn/trig.hpp"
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

}  // namespace
}  // namespace chutedyn::test
