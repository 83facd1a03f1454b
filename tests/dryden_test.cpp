// Dryden turbulence against MIL-F-8785C's formulas: scale lengths and
// intensities, the exact discretisation, and the statistics of a long run.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename Scalar>
class DrydenTest : public ::testing::Test {};
TYPED_TEST_SUITE(DrydenTest, Scalars, );

TYPED_TEST(DrydenTest, ScalesFollowTheLowAltitudeFormulas) {
  using S = TypeParam;
  DrydenConfig<S> c;
  c.w20_m_s = dryden_w20_m_s<S>(TurbulenceLevel::moderate);
  const DrydenTurbulence<S> dryden(c);
  const double tol = is_float<S> ? 1e-5 : 1e-12;
  EXPECT_NEAR(d(c.w20_m_s), 30 * 1852.0 / 3600.0, 1e-5);
  for (double h_ft : {10.0, 20.0, 100.0, 500.0, 1000.0}) {
    const DrydenScales<S> s = dryden.scales(static_cast<S>(h_ft * 0.3048));
    const double base = 0.177 + 0.000823 * h_ft;
    const double sigma_w = 0.1 * d(c.w20_m_s);
    EXPECT_NEAR(d(s.length_w_m) / 0.3048, h_ft, tol * h_ft);
    EXPECT_NEAR(d(s.length_u_m) / 0.3048, h_ft / std::pow(base, 1.2), tol * 10 * h_ft);
    EXPECT_NEAR(d(s.length_v_m), d(s.length_u_m), 0.0);
    EXPECT_NEAR(d(s.sigma_w_m_s), sigma_w, tol);
    EXPECT_NEAR(d(s.sigma_u_m_s), sigma_w / std::pow(base, 0.4), tol * 10);
  }
  // At 1000 ft the horizontal and vertical scales meet (MIL-HDBK-1797).
  const DrydenScales<S> top = dryden.scales(S(304.8));
  EXPECT_NEAR(d(top.length_u_m) / d(top.length_w_m), 1.0, 2e-3);
  EXPECT_NEAR(d(top.sigma_u_m_s) / d(top.sigma_w_m_s), 1.0, 1e-3);
}

// The step covariance Q_n(r) = integral_0^r p^n exp(-2p) dp, against
// Simpson's rule with 2000 panels (error ~ r^5 / 2000^4 ~ 1e-13).
TYPED_TEST(DrydenTest, StepCovarianceIsTheExactIntegral) {
  using S = TypeParam;
  for (double r : {1e-4, 0.003, 0.05, 0.3, 0.4999, 0.5, 0.8, 2.0, 7.0}) {
    double ref[3] = {0, 0, 0};
    const int n = 2000;
    for (int i = 0; i <= n; ++i) {
      const double p = r * i / n;
      const double w = (i == 0 || i == n) ? 1 : (i % 2 == 1 ? 4 : 2);
      for (int k = 0; k < 3; ++k)
        ref[k] += w * std::pow(p, k) * std::exp(-2 * p);
    }
    for (double& v : ref)
      v *= r / n / 3;
    S q0 = 0, q1 = 0, q2 = 0;
    DrydenTurbulence<S>::step_covariance(static_cast<S>(r), q0, q1, q2);
    const double rel = is_float<S> ? 2e-5 : 1e-9;
    EXPECT_NEAR(d(q0), ref[0], rel * ref[0]) << "r = " << r;
    EXPECT_NEAR(d(q1), ref[1], rel * ref[1]) << "r = " << r;
    EXPECT_NEAR(d(q2), ref[2], rel * ref[2]) << "r = " << r;
  }
}

// A long run at fixed altitude and airspeed: the variance and the
// autocorrelation of each component against the Dryden forms.
//
// Tolerances from the run length: N = 2e6 steps of 0.01 s at V = 20 m/s and
// h = 20 ft gives T_u = T_v = L_u / V = 2.19 s and T_w = 0.30 s, so about
// 20000 s / (2 T) = 4600 independent intervals for u and v. The sample
// variance then has a relative standard error of sqrt(2 / 4600) = 2 %, the
// standard deviation 1 %, and a normalised autocorrelation about
// sqrt(1 / 4600) = 1.5 %. Tolerances are 4 % on sigma (u, v), 2 % for w, and
// 0.06 / 0.03 on the autocorrelations: about 4 standard errors.
TYPED_TEST(DrydenTest, LongRunHasTheDrydenVarianceAndCorrelation) {
  using S = TypeParam;
  DrydenConfig<S> c;
  c.seed = 7;
  c.w20_m_s = dryden_w20_m_s<S>(TurbulenceLevel::severe);
  c.origin_altitude_m = S(20 * 0.3048);
  c.mean_wind_heading_rad = S(0.5);
  DrydenTurbulence<S> dryden(c);
  StateVector<S> y = StateVector<S>::Zero();
  const WindStepContext<S> ctx{&y, S(20)};
  const S h = S(0.01);
  const int n = 2000000, warmup = 2000;
  std::vector<double> u(n), v(n), w(n);
  const double ch = std::cos(0.5), sh = std::sin(0.5);
  for (int i = -warmup; i < n; ++i) {
    const S t = static_cast<S>(i + warmup) * h;
    const std::uint32_t flags = dryden.begin_step(t, h, ctx);
    dryden.end_step(true);
    ASSERT_EQ(flags, 0u);
    if (i < 0) continue;
    const Vector3<S> g = dryden.latest_m_s();
    u[static_cast<size_t>(i)] = ch * d(g.x()) + sh * d(g.y());   // along the mean wind
    v[static_cast<size_t>(i)] = -sh * d(g.x()) + ch * d(g.y());  // across it
    w[static_cast<size_t>(i)] = d(g.z());
  }
  const DrydenScales<S> s = dryden.scales(c.origin_altitude_m);
  const auto sigma = [&](const std::vector<double>& x) {
    double m = 0, m2 = 0;
    for (double e : x) {
      m += e;
      m2 += e * e;
    }
    m /= n;
    return std::sqrt(m2 / n - m * m);
  };
  const auto correlation = [&](const std::vector<double>& x, int lag) {
    double sxy = 0, sxx = 0;
    for (int i = 0; i + lag < n; ++i)
      sxy += x[static_cast<size_t>(i)] * x[static_cast<size_t>(i + lag)];
    for (double e : x)
      sxx += e * e;
    return (sxy / (n - lag)) / (sxx / n);
  };
  EXPECT_NEAR(sigma(u) / d(s.sigma_u_m_s), 1.0, 0.04);
  EXPECT_NEAR(sigma(v) / d(s.sigma_v_m_s), 1.0, 0.04);
  EXPECT_NEAR(sigma(w) / d(s.sigma_w_m_s), 1.0, 0.02);
  this->RecordProperty("sigma_u_ratio", std::to_string(sigma(u) / d(s.sigma_u_m_s)));
  this->RecordProperty("sigma_v_ratio", std::to_string(sigma(v) / d(s.sigma_v_m_s)));
  this->RecordProperty("sigma_w_ratio", std::to_string(sigma(w) / d(s.sigma_w_m_s)));
  const double tu = d(s.length_u_m) / 20, tw = d(s.length_w_m) / 20;
  for (double f : {0.5, 1.0, 2.0}) {
    const int lag_u = static_cast<int>(std::lround(f * tu / 0.01));
    const int lag_w = static_cast<int>(std::lround(f * tw / 0.01));
    const double ru = lag_u * 0.01 / tu, rw = lag_w * 0.01 / tw;
    EXPECT_NEAR(correlation(u, lag_u), std::exp(-ru), 0.06) << "u, tau = " << f << " T";
    EXPECT_NEAR(correlation(v, lag_u), (1 - ru / 2) * std::exp(-ru), 0.06) << "v, " << f << " T";
    EXPECT_NEAR(correlation(w, lag_w), (1 - rw / 2) * std::exp(-rw), 0.03) << "w, " << f << " T";
  }
  // u and w are independent processes.
  double cross = 0;
  for (int i = 0; i < n; ++i)
    cross += u[static_cast<size_t>(i)] * w[static_cast<size_t>(i)];
  EXPECT_NEAR(cross / n / (sigma(u) * sigma(w)), 0.0, 0.06);
}

// The discretisation is exact, so a step far longer than the time constant
// keeps the variance (forward Euler, z += -z r + ..., diverges for r > 2).
TYPED_TEST(DrydenTest, StepLongerThanTheTimeConstantStaysStationary) {
  using S = TypeParam;
  DrydenConfig<S> c;
  c.w20_m_s = S(10);
  c.origin_altitude_m = S(10 * 0.3048);  // L_w = 3 m
  DrydenTurbulence<S> dryden(c);
  StateVector<S> y = StateVector<S>::Zero();
  const WindStepContext<S> ctx{&y, S(30)};  // T_w = 0.1 s, step 0.5 s: r = 5
  double m2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    dryden.begin_step(static_cast<S>(i) * S(0.5), S(0.5), ctx);
    dryden.end_step(true);
    const double z = d(dryden.latest_m_s().z());
    ASSERT_TRUE(std::isfinite(z));
    m2 += z * z;
  }
  // Nearly independent samples: relative error of sigma ~ 1 / sqrt(2n) = 0.16 %.
  EXPECT_NEAR(std::sqrt(m2 / n) / d(dryden.scales(c.origin_altitude_m).sigma_w_m_s), 1.0, 0.01);
}

TYPED_TEST(DrydenTest, InterpolatesAcrossTheStepAndReportsItsLimits) {
  using S = TypeParam;
  DrydenConfig<S> c;
  c.w20_m_s = S(15);
  c.origin_altitude_m = S(100);
  DrydenTurbulence<S> dryden(c);
  StateVector<S> y = StateVector<S>::Zero();
  EXPECT_EQ(dryden.begin_step(S(0), S(0.01), {&y, S(10)}), 0u);
  dryden.end_step(true);
  const Vector3<S> a = dryden.latest_m_s();
  EXPECT_EQ(dryden.begin_step(S(0.01), S(0.01), {&y, S(10)}), 0u);
  dryden.end_step(true);
  const Vector3<S> b = dryden.latest_m_s();
  const Vector3<S> x = Vector3<S>::Zero();
  EXPECT_NEAR(d((dryden(S(0.01), x) - a).norm()), 0.0, 1e-6);
  EXPECT_NEAR(d((dryden(S(0.015), x) - (a + b) / 2).norm()), 0.0, 1e-5);
  EXPECT_NEAR(d((dryden(S(0.02), x) - b).norm()), 0.0, 1e-6);
  // Below 10 ft and above 1000 ft, and too slow: flagged, never NaN.
  y(state::z1) = S(98);  // 2 m above ground
  EXPECT_EQ(dryden.begin_step(S(0.02), S(0.01), {&y, S(10)}),
            wind_flag::turbulence_altitude_limited);
  dryden.end_step(true);
  y(state::z1) = S(-300);  // 400 m
  EXPECT_EQ(dryden.begin_step(S(0.03), S(0.01), {&y, S(0)}),
            wind_flag::turbulence_altitude_limited | wind_flag::turbulence_airspeed_floored);
  EXPECT_TRUE(std::isfinite(dryden.latest_m_s().sum()));
  // reset() repeats the sequence; another seed does not.
  dryden.reset();
  y(state::z1) = 0;
  dryden.begin_step(S(0), S(0.01), {&y, S(10)});
  dryden.end_step(true);
  EXPECT_EQ(d(dryden.latest_m_s().x()), d(a.x()));
  c.seed = 2;
  DrydenTurbulence<S> other(c);
  other.begin_step(S(0), S(0.01), {&y, S(10)});
  EXPECT_NE(d(other.latest_m_s().x()), d(a.x()));
}

TYPED_TEST(DrydenTest, InvalidConfigurationIsNamed) {
  using S = TypeParam;
  DrydenConfig<S> c;
  c.w20_m_s = S(-1);
  EXPECT_EQ(DrydenTurbulence<S>(c).validate(), Status::turbulence_parameter_invalid);
  c.w20_m_s = S(1);
  c.airspeed_floor_m_s = 0;
  EXPECT_EQ(DrydenTurbulence<S>(c).validate(), Status::turbulence_parameter_invalid);
  // Each field on its own: not finite.
  const S infinite = std::numeric_limits<S>::infinity();
  for (int field = 0; field < 4; ++field) {
    DrydenConfig<S> d;
    d.w20_m_s = S(1);
    S* fields[] = {&d.w20_m_s, &d.origin_altitude_m, &d.mean_wind_heading_rad,
                   &d.airspeed_floor_m_s};
    EXPECT_EQ(DrydenTurbulence<S>(d).validate(), Status::ok);
    *fields[field] = field % 2 == 0 ? infinite : std::numeric_limits<S>::quiet_NaN();
    EXPECT_EQ(DrydenTurbulence<S>(d).validate(), Status::turbulence_parameter_invalid)
        << "field " << field;
  }
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S, DrydenTurbulence<S>> sim;
  EXPECT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), DrydenTurbulence<S>(c)),
            Status::turbulence_parameter_invalid);
  EXPECT_FALSE(sim.initialised());
}

// Severe turbulence in the loop: every step succeeds, the run repeats after
// reset, and the canopy is disturbed more than in still air.
TYPED_TEST(DrydenTest, DrivesTheSimulatorReproducibly) {
  using S = TypeParam;
  const auto ref = load_reference<S>("aeroconical-still-air.json");
  DrydenConfig<S> c;
  c.w20_m_s = dryden_w20_m_s<S>(TurbulenceLevel::severe);
  c.origin_altitude_m = S(300);
  Simulator<S, DrydenTurbulence<S>> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), DrydenTurbulence<S>(c)),
            Status::ok);
  Simulator<S> calm;
  ASSERT_EQ(calm.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  double max_phi = 0, max_phi_calm = 0;
  for (int i = 0; i < 3000; ++i) {
    ASSERT_TRUE(sim.step().ok()) << "step " << i;
    ASSERT_TRUE(calm.step().ok());
    if (i > 1000) {
      max_phi = std::max(max_phi, std::abs(d(sim.state()(state::phi))));
      max_phi_calm = std::max(max_phi_calm, std::abs(d(calm.state()(state::phi))));
    }
  }
  EXPECT_GT(max_phi, 10 * max_phi_calm + 0.01);  // still air stays in its plane
  const StateVector<S> end = sim.state();
  ASSERT_EQ(sim.reset(), Status::ok);
  for (int i = 0; i < 3000; ++i)
    ASSERT_TRUE(sim.step().ok());
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(d(sim.state()(i)), d(end(i)));
}

}  // namespace
}  // namespace chutedyn::test
