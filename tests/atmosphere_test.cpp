// The standard atmosphere (atmosphere.hpp) against the published 1976 US
// Standard Atmosphere, and a descent through it against the analytic
// terminal velocity at each altitude.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "chutedyn/chutedyn.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename S>
class AtmosphereTest : public ::testing::Test {};
TYPED_TEST_SUITE(AtmosphereTest, Scalars, );

// U.S. Standard Atmosphere, 1976 (NOAA/NASA/USAF), table I, geometric
// altitude: density in kg/m^3 to the table's five digits.
struct Published {
  double h_m, density, temperature_k, pressure_pa;
};
constexpr Published kTable[] = {
    {0, 1.2250, 288.15, 1.01325e5},      {1000, 1.1117, 281.65, 8.9876e4},
    {5000, 0.73643, 255.68, 5.4048e4},   {10000, 0.41351, 223.25, 2.6500e4},
    {11000, 0.36480, 216.77, 2.2700e4},  {15000, 0.19476, 216.65, 1.2112e4},
    {20000, 0.088910, 216.65, 5.5293e3},
};

TYPED_TEST(AtmosphereTest, MatchesThePublishedTable) {
  using S = TypeParam;
  for (const Published& row : kTable) {
    const AtmosphereSample<S> a = Us1976Atmosphere<S>::at(static_cast<S>(row.h_m));
    EXPECT_TRUE(a.inside) << row.h_m;
    // Half a unit in the table's last digit, plus float's rounding.
    EXPECT_NEAR(d(a.density_kg_m3) / row.density, 1.0, 6e-5) << row.h_m;
    EXPECT_NEAR(d(a.temperature_k), row.temperature_k, 0.006) << row.h_m;
    EXPECT_NEAR(d(a.pressure_pa) / row.pressure_pa, 1.0, 6e-5) << row.h_m;
  }
  // Continuous at the tropopause (the layers meet at 11 km geopotential).
  const S h11 = S(11000.0 * 6356766.0 / (6356766.0 - 11000.0));
  const S below = std::nextafter(h11, S(0)), above = std::nextafter(h11, S(1e9));
  EXPECT_NEAR(d(Us1976Atmosphere<S>::at(below).density_kg_m3) /
                  d(Us1976Atmosphere<S>::at(above).density_kg_m3),
              1.0, 1e-5);
}

TYPED_TEST(AtmosphereTest, OutsideTheRangeIsSaidAndStaysFinite) {
  using S = TypeParam;
  for (S h : {S(-5001), S(20001), S(1e9), -std::numeric_limits<S>::infinity(),
              std::numeric_limits<S>::quiet_NaN()}) {
    const AtmosphereSample<S> a = Us1976Atmosphere<S>::at(h);
    EXPECT_FALSE(a.inside) << h;
    EXPECT_TRUE(std::isfinite(a.density_kg_m3) && a.density_kg_m3 > S(0)) << h;
  }
}

// An axial descent from 12 km: everywhere the weight balances the drag,
// m g = rho(h) w^2 (CT0 S0 + CDp Sp) / 2, so w = sqrt(2 m g / (rho (CT0 S0
// + CDp Sp))). The density changes slowly against the time to settle
// (a scale height of 6-8 km against a few seconds at 20-40 m/s), so the
// descent follows that terminal velocity with a lag of order
// (w / g) (w / H) ~ 0.3 %.
TYPED_TEST(AtmosphereTest, DescentFollowsTheTerminalVelocityOfEachAltitude) {
  using S = TypeParam;
  Parameters<S> p = plain_parameters<S>();
  p.environment.atmosphere = AtmosphereModel::us1976;
  p.environment.origin_altitude_msl_m = S(12000);
  InitialState<S> x0;
  x0.w_m_s = S(40);
  AnySimulator<S> sim;
  ASSERT_EQ(sim.init(p, plain_table<S>(), x0, S(0.01)), Status::ok);
  const double m = d(mass_properties_of(p).body_mass_kg);
  const double area = 0.8 * kPi<double> * 7.32 * 7.32 / 4 + 0.9 * 0.25;
  double worst = 0;
  int checks = 0;
  for (int n = 1; n <= 30000; ++n) {  // 300 s, down to about 8 km
    ASSERT_TRUE(sim.step().ok()) << n;
    if (n % 1000 != 0 || n < 3000) continue;
    const double h = 12000.0 - d(sim.state()(state::z1));
    const double rho = d(Us1976Atmosphere<double>::at(h).density_kg_m3);
    const double terminal = std::sqrt(2 * m * 9.80665 / (rho * area));
    worst = std::max(worst, std::abs(d(sim.state()(state::w)) / terminal - 1));
    ++checks;
  }
  this->RecordProperty("worst_relative_deviation", std::to_string(worst));
  EXPECT_EQ(checks, 28);
  EXPECT_LT(worst, 5e-3);
  // And it did descend through a good part of the atmosphere.
  EXPECT_GT(d(sim.state()(state::z1)), 3500.0);
}

TYPED_TEST(AtmosphereTest, ConstantDensityIsThePapersAndTheDefault) {
  using S = TypeParam;
  EXPECT_EQ(Parameters<S>{}.environment.atmosphere, AtmosphereModel::constant_density);
  // The standard's sea-level density as the constant, flown near sea level:
  // both models give the same descent to the density's change over 20 m.
  Parameters<S> constant = plain_parameters<S>(), standard = constant;
  constant.environment.air_density_kg_m3 = S(1.225);
  standard.environment.atmosphere = AtmosphereModel::us1976;
  standard.environment.origin_altitude_msl_m = S(0);
  InitialState<S> x0;
  x0.w_m_s = S(7);
  x0.z1_m = S(-10);
  AnySimulator<S> a, b;
  ASSERT_EQ(a.init(constant, plain_table<S>(), x0, S(0.01)), Status::ok);
  ASSERT_EQ(b.init(standard, plain_table<S>(), x0, S(0.01)), Status::ok);
  for (int n = 0; n < 300; ++n) {
    ASSERT_TRUE(a.step().ok());
    ASSERT_TRUE(b.step().ok());
  }
  // 20 m of descent changes the density by 0.2 %, w by 0.1 %.
  EXPECT_NEAR(d(b.state()(state::w)) / d(a.state()(state::w)), 1.0, 2e-3);
}

TYPED_TEST(AtmosphereTest, LeavingTheRangeFailsTheStepAndKeepsTheState) {
  using S = TypeParam;
  Parameters<S> p = plain_parameters<S>();
  p.environment.atmosphere = AtmosphereModel::us1976;
  p.environment.origin_altitude_msl_m = S(-4990);  // 10 m above the lowest altitude
  InitialState<S> x0;
  x0.w_m_s = S(7);
  AnySimulator<S> sim;
  ASSERT_EQ(sim.init(p, plain_table<S>(), x0, S(0.01)), Status::ok);
  Status last = Status::ok;
  int n = 0;
  StateVector<S> before = sim.state();
  while (last == Status::ok && n < 1000) {
    before = sim.state();
    last = sim.step().status;
    ++n;
  }
  EXPECT_EQ(last, Status::altitude_outside_atmosphere);
  EXPECT_EQ(sim.state(), before);
  EXPECT_GT(n, 50);  // about 0.8 s at 7 m/s (the payload hangs 4.5 m lower)
  // Starting outside is refused at init, with the same status.
  p.environment.origin_altitude_msl_m = S(25000);
  EXPECT_EQ(sim.init(p, plain_table<S>(), x0, S(0.01)), Status::altitude_outside_atmosphere);
}

TYPED_TEST(AtmosphereTest, BadSettingsAreNamed) {
  using S = TypeParam;
  Parameters<S> p = plain_parameters<S>();
  p.environment.atmosphere = static_cast<AtmosphereModel>(7);
  EXPECT_EQ(p.validate(), Status::atmosphere_invalid);
  p.environment.atmosphere = AtmosphereModel::us1976;
  p.environment.origin_altitude_msl_m = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(p.validate(), Status::atmosphere_invalid);
  EXPECT_NE(std::string(status_name(Status::altitude_outside_atmosphere)).find("-5 km to 20 km"),
            std::string::npos);
}

}  // namespace
}  // namespace chutedyn::test
