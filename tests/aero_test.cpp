// The INITL conversion, the interpolation, and the behaviour beyond the last
// table angle (MODEL.md section 4).
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename Scalar>
class AeroTest : public ::testing::Test {};
TYPED_TEST_SUITE(AeroTest, Scalars, );

// A few ULPs of an O(1) coefficient.
template <typename S>
double ulps(double n) {
  return n * static_cast<double>(std::numeric_limits<S>::epsilon());
}

TYPED_TEST(AeroTest, ConversionFollowsTheFormulas) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  const double d_over_d0 =
      ref.spec.params.canopy.apex_to_centroid_m / ref.spec.params.canopy.nominal_diameter_m;
  AeroCoefficients<S> aero;
  ASSERT_EQ(aero.build(ref.table, static_cast<S>(d_over_d0)), Status::ok);
  ASSERT_EQ(aero.size(), 19u);
  EXPECT_TRUE(aero.uniform());
  for (std::size_t i = 0; i < ref.spec.table.size(); ++i) {
    const auto& row = ref.spec.table[i];
    const double a = row.alpha_deg * kPi<double> / 180;
    const double cn = row.cl * std::cos(a) + row.cd * std::sin(a);
    const double ct = row.cd * std::cos(a) - row.cl * std::sin(a);
    const double cm = row.cm_apex - d_over_d0 * cn;
    EXPECT_NEAR(d(aero.cn(i)), cn, ulps<S>(8)) << row.alpha_deg;
    EXPECT_NEAR(d(aero.ct(i)), ct, ulps<S>(8)) << row.alpha_deg;
    EXPECT_NEAR(d(aero.cm(i)), cm, ulps<S>(8)) << row.alpha_deg;
  }
  // The synthetic flat circular data: CN negative up to the 25 deg trim.
  EXPECT_LT(d(aero.cn(2)), 0.0);
}

TYPED_TEST(AeroTest, InterpolationHitsTablePointsAndIsLinearBetween) {
  using S = TypeParam;
  const auto ref = load_reference<S>("aeroconical-still-air.json");
  AeroCoefficients<S> aero;
  ASSERT_EQ(aero.build(ref.table, S(0.17)), Status::ok);
  for (std::size_t i = 0; i < aero.size(); ++i) {
    const auto at = aero.lookup(aero.alpha_rad(i));
    EXPECT_NEAR(d(at.cn), d(aero.cn(i)), ulps<S>(4)) << i;
    EXPECT_NEAR(d(at.ct), d(aero.ct(i)), ulps<S>(4)) << i;
    EXPECT_NEAR(d(at.cm), d(aero.cm(i)), ulps<S>(4)) << i;
    EXPECT_FALSE(at.beyond_table);
    if (i + 1 < aero.size()) {
      for (double f : {0.25, 0.5, 0.9}) {
        const S a =
            aero.alpha_rad(i) + static_cast<S>(f) * (aero.alpha_rad(i + 1) - aero.alpha_rad(i));
        const auto mid = aero.lookup(a);
        EXPECT_NEAR(d(mid.cn), (1 - f) * d(aero.cn(i)) + f * d(aero.cn(i + 1)), ulps<S>(8));
        EXPECT_NEAR(d(mid.ct), (1 - f) * d(aero.ct(i)) + f * d(aero.ct(i + 1)), ulps<S>(8));
        EXPECT_NEAR(d(mid.cm), (1 - f) * d(aero.cm(i)) + f * d(aero.cm(i + 1)), ulps<S>(8));
      }
    }
  }
}

TYPED_TEST(AeroTest, NonUniformGridIsSearchedCorrectly) {
  using S = TypeParam;
  AeroTableData<S> t;
  const double deg[] = {0, 2, 5, 11, 20, 33, 47, 60, 75, 90, 120};
  for (double a : deg) {
    const double r = a * kPi<double> / 180;
    ASSERT_EQ(t.add_point(static_cast<S>(r), static_cast<S>(std::sin(r)), static_cast<S>(1 + r * r),
                          static_cast<S>(r)),
              Status::ok);
  }
  AeroCoefficients<S> aero;
  ASSERT_EQ(aero.build(t, S(0)), Status::ok);
  EXPECT_FALSE(aero.uniform());
  // Compare with a brute-force linear interpolation of the converted values.
  for (int k = 0; k <= 1200; ++k) {
    const double a = k * (120.0 / 1200) * kPi<double> / 180;
    std::size_t i = 0;
    while (i + 2 < aero.size() && d(aero.alpha_rad(i + 1)) <= a)
      ++i;
    const double f = (a - d(aero.alpha_rad(i))) / (d(aero.alpha_rad(i + 1)) - d(aero.alpha_rad(i)));
    const double cn = (1 - f) * d(aero.cn(i)) + f * d(aero.cn(i + 1));
    EXPECT_NEAR(d(aero.lookup(static_cast<S>(a)).cn), cn, ulps<S>(16)) << a;
  }
}

TYPED_TEST(AeroTest, BeyondTheLastAngleTheTableIsMirroredAndFlagged) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  AeroCoefficients<S> aero;
  ASSERT_EQ(aero.build(ref.table, S(0.17)), Status::ok);
  for (double deg : {95.0, 120.0, 150.0, 179.0, 180.0}) {
    const S a = deg_to_rad(static_cast<S>(deg));
    const auto back = aero.lookup(a);
    const auto mirror = aero.lookup(kPi<S> - a);
    EXPECT_TRUE(back.beyond_table) << deg;
    EXPECT_FALSE(mirror.beyond_table) << deg;
    EXPECT_NEAR(d(back.cn), d(mirror.cn), ulps<S>(8));
    EXPECT_NEAR(d(back.ct), -d(mirror.ct), ulps<S>(8));
    EXPECT_NEAR(d(back.cm), -d(mirror.cm), ulps<S>(8));
  }
  // Exactly at the last angle: still the table.
  EXPECT_FALSE(aero.lookup(aero.last_alpha_rad()).beyond_table);
}

TYPED_TEST(AeroTest, ATableToOneEightyIsNeverMirrored) {
  using S = TypeParam;
  AeroTableData<S> t;
  EXPECT_EQ(t.add_point(S(0), S(0), S(1), S(0)), Status::ok);
  EXPECT_EQ(t.add_point(kPi<S> / 2, S(0.5), S(0.5), S(0.1)), Status::ok);
  EXPECT_EQ(t.add_point(kPi<S>, S(0), S(1), S(0)), Status::ok);
  AeroCoefficients<S> aero;
  ASSERT_EQ(aero.build(t, S(0)), Status::ok);
  EXPECT_FALSE(aero.lookup(kPi<S>).beyond_table);
  // CT = CD cos(pi) - CL sin(pi) = (1)(-1) = -1.
  EXPECT_NEAR(d(aero.lookup(kPi<S>).ct), -1.0, ulps<S>(8));
}

TYPED_TEST(AeroTest, NonFiniteIncidenceDoesNotIndexOutOfTheTable) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  AeroCoefficients<S> aero;
  ASSERT_EQ(aero.build(ref.table, S(0.17)), Status::ok);
  // Only reachable with a non-finite wind, which the step rejects; the
  // lookup itself must stay inside the arrays (checked under ASan/UBSan).
  const auto r = aero.lookup(std::numeric_limits<S>::quiet_NaN());
  (void)r;
  const auto big = aero.lookup(S(1e30));
  EXPECT_TRUE(big.beyond_table);
}

}  // namespace
}  // namespace chutedyn::test
