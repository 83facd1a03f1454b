// The core's tests that make sense on a microcontroller, run on the emulated
// Cortex-M4F (float) and M7 (double): analytic limits, the integrator's order,
// the tables, every kind of fault, reproducibility, and the recorded random
// sequence and turbulence (the same bits as on the host).
#include <cstdint>
#include <cstring>
#include <limits>

#include "../determinism_golden.hpp"
#include "chutedyn/chutedyn.hpp"
#include "chutedyn/port/nmea_mwv.h"
#include "chutedyn/port/sensor_wind.hpp"
#include "target_test.hpp"

namespace {

using namespace chutedyn;
using S = Real;  // the target's scalar
constexpr bool kFloat = sizeof(S) == 4;

Parameters<S> plain_parameters() {
  Parameters<S> p;
  p.canopy = {S(7.32), S(4.9776), S(1.2444), S(0.5), S(8), S(12), S(20)};
  p.payload = {S(100), S(4.5), S(0.9), S(0.25), S(8), S(2)};
  return p;
}

// One for the program's life: a simulator keeps a view of its table.
const AeroTableData<S>& plain_table() {
  static AeroTableData<S> t;
  if (t.count == 0) {
    CHECK(t.add_point(S(0), S(0), S(0.80), S(0)) == Status::ok);
    CHECK(t.add_point(deg_to_rad(S(45)), S(-0.32), S(0.53), S(0.10)) == Status::ok);
    CHECK(t.add_point(deg_to_rad(S(90)), S(-0.08), S(0.31), S(0.20)) == Status::ok);
  }
  return t;
}

// In a vacuum the mass centre falls as g t^2 / 2; the integrator is exact
// for quadratics, so only rounding remains.
TARGET_TEST(FreeFallInVacuumIsTheParabola) {
  Parameters<S> p = plain_parameters();
  p.environment.air_density_kg_m3 = 0;
  Simulator<S> sim;
  CHECK(sim.init(p, plain_table(), InitialState<S>{}, S(0.01)) == Status::ok);
  for (int i = 0; i < 300; ++i)
    CHECK(sim.step().ok());
  const double g = 9.80665, t = 3.0;
  CHECK_NEAR(sim.state()(state::z1), 0.5 * g * t * t, kFloat ? 2e-4 : 1e-9);
  CHECK_NEAR(sim.state()(state::w), g * t, kFloat ? 2e-5 : 1e-11);
}

// Axial descent reaches sqrt(2 m g / (rho (CT(0) S0 + CDp Sp))).
TARGET_TEST(AxialDescentReachesTerminalVelocity) {
  InitialState<S> x0;
  x0.w_m_s = S(20);
  Simulator<S> sim;
  CHECK(sim.init(plain_parameters(), plain_table(), x0, S(0.01)) == Status::ok);
  for (int i = 0; i < 3000; ++i)
    CHECK(sim.step().ok());
  const double s0 = 3.14159265358979 * 7.32 * 7.32 / 4;
  const double w_t = std::sqrt(2 * 108 * 9.80665 / (1.225 * (0.80 * s0 + 0.9 * 0.25)));
  CHECK_NEAR(sim.state()(state::w), w_t, 1e-3 * w_t);
}

TARGET_TEST(LambCoefficientsOfTheEllipsoid) {
  const ApparentMassCoefficients<S> half = lamb_coefficients(S(0.5));
  CHECK_NEAR(half.k1, 0.30959, 2e-5);
  CHECK_NEAR(half.k3, 1.11506, 2e-5);
  CHECK_NEAR(half.k1p, 0.33858, 2e-5);
  const ApparentMassCoefficients<S> sphere = lamb_coefficients(S(1));
  CHECK_NEAR(sphere.k1, 0.5, 1e-5);  // Lamb's sphere: half the displaced mass
  CHECK_NEAR(sphere.k3, 0.5, 1e-5);
}

// Fourth order: halving the step divides the error on y'' = -y by about 16.
struct Oscillator {
  std::uint32_t operator()(S /*t*/, const Eigen::Matrix<S, 2, 1>& y,
                           Eigen::Matrix<S, 2, 1>& dydt) const {
    dydt(0) = y(1);
    dydt(1) = -y(0);
    return 0u;
  }
};

double oscillator_error(S h) {
  Abm4Stepper<S, 2> stepper;
  Oscillator sys;
  Abm4Stepper<S, 2>::Point point;
  point.y = Eigen::Matrix<S, 2, 1>(S(1), S(0));
  Eigen::Matrix<S, 2, 1> err;
  if (stepper.start(sys, S(0), point.y) != 0u) return 1;
  const int n = static_cast<int>(2.0 / static_cast<double>(h) + 0.5);
  for (int i = 0; i < n; ++i)
    (void)step_in_place(stepper, sys, static_cast<S>(i) * h, h, point, err);
  return std::fabs(static_cast<double>(point.y(0)) - std::cos(2.0));
}

TARGET_TEST(IntegratorIsFourthOrder) {
  if (kFloat) {
    // In float the rounding of each step (1e-7) is not far below the
    // truncation error at steps the method is accurate for, so the ratio
    // falls short of 16 (measured 11.3 at h = 0.2 / 0.1, as on the host):
    // require more than third order (8) and no more than 16 plus margin.
    const double ratio = oscillator_error(S(0.2)) / oscillator_error(S(0.1));
    CHECK(ratio > 9.0 && ratio < 20.0);
  } else {
    const double ratio = oscillator_error(S(0.02)) / oscillator_error(S(0.01));
    CHECK_NEAR(ratio, 16.0, 2.0);
  }
}

TARGET_TEST(TableInterpolatesLinearlyAndMirrors) {
  Model<S> model;
  CHECK(model.init(plain_parameters(), plain_table()) == Status::ok);
  const AeroSample<S> mid = model.canopy().table().lookup(deg_to_rad(S(22.5)));
  const AeroSample<S> a = model.canopy().table().lookup(S(0));
  const AeroSample<S> b = model.canopy().table().lookup(deg_to_rad(S(45)));
  CHECK_NEAR(mid.cn, 0.5 * (static_cast<double>(a.cn) + static_cast<double>(b.cn)), 1e-5);
  CHECK(!mid.beyond_table);
  // Past the last angle (90 deg) the table is mirrored: CN(pi - a), -CT, -CM.
  const AeroSample<S> back = model.canopy().table().lookup(deg_to_rad(S(157.5)));
  CHECK(back.beyond_table);
  CHECK_NEAR(back.cn, mid.cn, 1e-5);
  CHECK_NEAR(back.ct, -mid.ct, 1e-5);
  CHECK_NEAR(back.cm, -mid.cm, 1e-5);
}

TARGET_TEST(BadParametersAreNamed) {
  Parameters<S> p = plain_parameters();
  p.payload.mass_kg = S(-1);
  Simulator<S> sim;
  CHECK(sim.init(p, plain_table(), InitialState<S>{}, S(0.01)) == Status::payload_mass_invalid);
  AeroTableData<S> t;
  CHECK(t.add_point(S(0), S(0), S(0.8), S(0)) == Status::ok);
  CHECK(t.add_point(S(0.5), S(0), S(0.5), S(0)) == Status::ok);
  CHECK(t.add_point(S(0.4), S(0), S(0.5), S(0)) == Status::ok);
  CHECK(t.validate() == Status::table_not_monotonic);
  CHECK(sim.init(plain_parameters(), plain_table(), InitialState<S>{}, S(0)) ==
        Status::step_size_invalid);
}

TARGET_TEST(EulerSingularityKeepsTheState) {
  InitialState<S> x0;
  x0.w_m_s = S(10);
  x0.q_rad_s = S(3);  // pitching hard: theta reaches 90 deg within a second
  Simulator<S> sim;
  CHECK(sim.init(plain_parameters(), plain_table(), x0, S(0.01)) == Status::ok);
  Status last = Status::ok;
  StateVector<S> before = sim.state();
  for (int i = 0; i < 300 && last == Status::ok; ++i) {
    before = sim.state();
    last = sim.step().status;
  }
  CHECK(last == Status::euler_singularity);
  CHECK(std::memcmp(&before, &sim.state(), sizeof before) == 0);
}

struct NanAfterOneSecond {
  Vector3<S> operator()(S t, const Vector3<S>& /*x*/) const {
    return t > S(1) ? Vector3<S>(std::numeric_limits<S>::quiet_NaN(), 0, 0) : Vector3<S>::Zero();
  }
};

TARGET_TEST(NonFiniteWindKeepsTheState) {
  Simulator<S, NanAfterOneSecond> sim;
  InitialState<S> x0;
  x0.w_m_s = S(7);
  CHECK(sim.init(plain_parameters(), plain_table(), x0, S(0.01)) == Status::ok);
  for (int i = 0; i < 100; ++i)
    CHECK(sim.step().ok());
  const StateVector<S> before = sim.state();
  const StepResult<S> r = sim.step();
  CHECK(r.status == Status::wind_not_finite);
  CHECK(std::memcmp(&before, &sim.state(), sizeof before) == 0);
  CHECK(sim.step_count() == 100u);
}

// The Cortex-M FPUs compute with subnormals at full speed, so the core
// reads tiny states as they are there (numerics.hpp); where the scalar is
// in software (double on the M4F), and on the host, the flush stays.
TARGET_TEST(TinyStatesAreReadAsTheyAreWhereTheFpuHasThePrecision) {
#if defined(__ARM_ARCH_PROFILE) && defined(__ARM_FP)
  constexpr bool fpu_has_it = (__ARM_FP & (sizeof(S) == 4 ? 4 : 8)) != 0;
#else
  constexpr bool fpu_has_it = false;  // the host build of this suite
#endif
  CHECK(Numerics<S>::flush_inputs == !fpu_has_it);
  Model<S> model;
  CHECK(model.init(plain_parameters(), plain_table()) == Status::ok);
  StateVector<S> y = StateVector<S>::Zero();
  y(state::w) = S(7);
  y(state::q) = Numerics<S>::input_flush_limit / S(100);  // d theta/dt = q here
  StateVector<S> dydt;
  Diagnostics<S> diag;
  model.derivatives(S(0), y, StillAir<S>(), dydt, diag);
  CHECK(dydt(state::theta) == (fpu_has_it ? y(state::q) : S(0)));
}

TARGET_TEST(ResetRepeatsTheRunToTheBit) {
  InitialState<S> x0;
  x0.w_m_s = S(25);
  x0.theta_rad = deg_to_rad(S(20));
  Simulator<S> sim;
  CHECK(sim.init(plain_parameters(), plain_table(), x0, S(0.01)) == Status::ok);
  for (int i = 0; i < 500; ++i)
    CHECK(sim.step().ok());
  const StateVector<S> first = sim.state();
  CHECK(sim.reset() == Status::ok);
  for (int i = 0; i < 500; ++i)
    CHECK(sim.step().ok());
  CHECK(std::memcmp(&first, &sim.state(), sizeof first) == 0);
}

TARGET_TEST(RandomSequenceIsTheHostsToTheBit) {
  CHECK(golden::xoshiro_matches_recording());
}

TARGET_TEST(DrydenTurbulenceIsTheHostsToTheBit) {
  CHECK(golden::dryden_matches_recording<float>());
  CHECK(golden::dryden_matches_recording<double>());
}

TARGET_TEST(NmeaParserDecodesAndRejects) {
  chutedyn_nmea_parser p;
  chutedyn_nmea_init(&p);
  const char* good = "$WIMWV,270.0,T,4.0,M,A*27\r\n$WIMWV,270.0,T,4.0,M,A*28\r\n";
  chutedyn_mwv m{};
  int mwv = 0, bad = 0;
  for (const char* c = good; *c != '\0'; ++c) {
    const chutedyn_nmea_event e = chutedyn_nmea_feed(&p, static_cast<std::uint8_t>(*c), &m);
    mwv += e == CHUTEDYN_NMEA_MWV ? 1 : 0;
    bad += e == CHUTEDYN_NMEA_BAD_CHECKSUM ? 1 : 0;
  }
  CHECK(mwv == 1 && bad == 1);
  float v[3];
  CHECK(chutedyn_mwv_to_earth(&m, 0.0f, nullptr, v) == 0);
  CHECK_NEAR(v[1], 4.0, 1e-5);  // from the west: blowing east
}

TARGET_TEST(SensorAdapterFallsBackWithoutData) {
  chutedyn_nmea_wind_sensor nmea;
  chutedyn_nmea_wind_sensor_init(&nmea, 0.0f);
  using Wind = port::SensorWind<S, SteadyWind<S>>;
  Simulator<S, Wind> sim;
  InitialState<S> x0;
  x0.w_m_s = S(7);
  CHECK(sim.init(plain_parameters(), plain_table(), x0, S(0.01),
                 Wind(chutedyn_nmea_wind_sensor_hook(&nmea), port::SensorWindConfig<S>(),
                      SteadyWind<S>{Vector3<S>(0, 2, 0)})) == Status::ok);
  const StepResult<S> r = sim.step();
  CHECK(r.ok());
  CHECK((r.flags & port::sensor_flag::using_fallback) != 0u);
  CHECK((r.flags & port::sensor_flag::no_sample) != 0u);
}

}  // namespace

int main() {
  return target_test::run_all();
}
