// The core compiled as flight software compiles it: -fno-exceptions
// -fno-rtti -DEIGEN_NO_MALLOC (Eigen then asserts on any heap use). This file
// includes nothing but the core and the C library, so its object can be
// checked for references to malloc, operator new and the exception runtime.
#include <chutedyn/port/nmea_mwv.h>
#include <chutedyn/analysis.hpp>
#include <chutedyn/chutedyn.hpp>
#include <chutedyn/port/sensor_wind.hpp>
#include <chutedyn/port/wind_log_replay.hpp>
#include <cmath>
#include <cstring>

namespace {

// The aeroconical-like canopy and its three-point table, shared below.
template <typename S>
chutedyn::Parameters<S> canopy_parameters() {
  using namespace chutedyn;
  Parameters<S> p;
  p.canopy = {S(7.32), S(4.9776), S(1.2444), S(0.5), S(8), S(12), S(20)};
  p.payload = {S(100), S(4.5), S(0.9), S(0.25), S(8), S(2)};
  return p;
}

template <typename S>
chutedyn::AeroTableData<S> three_point_table() {
  using namespace chutedyn;
  AeroTableData<S> table;
  if (table.add_point(S(0), S(0), S(0.80), S(0)) != Status::ok ||
      table.add_point(deg_to_rad(S(45)), S(-0.32), S(0.53), S(0.10)) != Status::ok ||
      table.add_point(deg_to_rad(S(90)), S(-0.08), S(0.31), S(0.20)) != Status::ok)
    return AeroTableData<S>{};  // the simulator's init then refuses it
  return table;
}

template <typename S>
int run_descent(double* w_final, double* attitude_final) {
  using namespace chutedyn;
  const Parameters<S> p = canopy_parameters<S>();
  const AeroTableData<S> table = three_point_table<S>();
  InitialState<S> x0;
  x0.w_m_s = S(30);
  x0.theta_rad = deg_to_rad(S(2));
  Simulator<S, HalfSineGust<S>> sim;
  const auto gust = HalfSineGust<S>::make(S(3), S(4), S(10), Vector3<S>(S(0), S(1), S(0)));
  if (sim.init(p, table, x0, S(0.01), gust) != Status::ok) return 1;
  for (int i = 0; i < 6000; ++i)
    if (!sim.step().ok()) return 2;
  // The options: Kirchhoff's equations in the gust, quaternion attitude.
  Parameters<S> k = p;
  k.equations_of_motion = EquationsOfMotion::kirchhoff;
  using KirchhoffModel = ModelOf<TableCanopy, KirchhoffEquations, ConstantDensity>;
  Simulator<S, HalfSineGust<S>, AttitudeForm::quaternion, Abm4, KirchhoffModel> quat;
  if (quat.init(k, table, x0, S(0.01), gust) != Status::ok) return 5;
  for (int i = 0; i < 2000; ++i)
    if (!quat.step().ok()) return 6;
  // The two-angle grid (a const table, as in flash), built from the table.
  static S azimuth[5];
  static AeroGridPoint<S> points[3 * 5];
  for (int j = 0; j < 5; ++j)
    azimuth[j] = kPi<S> * S(j) / S(4);
  if (axisymmetric_grid_points(table, azimuth, 5, points) != Status::ok) return 7;
  const AeroGrid<S> grid{table.alpha_rad, 3, azimuth, 5, points};
  using GridModel = ModelOf<GridCanopy, PaperEquations, ConstantDensity>;
  Simulator<S, HalfSineGust<S>, AttitudeForm::euler, Abm4, GridModel> two_angle;
  if (two_angle.init(p, grid, x0, S(0.01), gust) != Status::ok) return 8;
  for (int i = 0; i < 2000; ++i)
    if (!two_angle.step().ok()) return 9;
  VariableStepSimulator<S> var;
  VariableStepOptions<S> o;
  o.absolute_tolerance = S(1e-5);
  if (var.init(p, table, x0, o) != Status::ok) return 3;
  if (var.advance_to(S(5)) != Status::ok) return 4;
  *w_final = static_cast<double>(sim.state()(state::w));
  *attitude_final = static_cast<double>(sim.outputs().attitude_rad);
  return 0;
}

// The wind issue's models and the sensor adapter under the same flags: a
// sensor fed by an NMEA stream, with every wind model summed as its
// fallback, and a log replay. Returns the number of failed steps, or a
// negative number if initialisation failed.
template <typename S>
int run_sensor_drop(double* y1_final) {
  using namespace chutedyn;
  const Parameters<S> p = canopy_parameters<S>();
  AeroTableData<S> table;
  if (table.add_point(S(0), S(0), S(0.80), S(0)) != Status::ok ||
      table.add_point(deg_to_rad(S(90)), S(-0.08), S(0.31), S(0.20)) != Status::ok)
    return -1;
  InitialState<S> x0;
  x0.w_m_s = S(7);
  WindMix<S> mix;
  WindProfile<S> profile;
  profile.set_origin_altitude_m(S(300));
  if (profile.add_point(S(0), Vector3<S>(S(0), S(0), S(0))) != Status::ok ||
      profile.add_point(S(400), Vector3<S>(S(0), S(6), S(0))) != Status::ok)
    return -1;
  DrydenConfig<S> dc;
  dc.w20_m_s = dryden_w20_m_s<S>(TurbulenceLevel::light);
  dc.origin_altitude_m = S(300);
  if (mix.set_profile(profile) != Status::ok ||
      mix.set_dryden(DrydenTurbulence<S>(dc)) != Status::ok)
    return -1;
  chutedyn_nmea_wind_sensor nmea;
  chutedyn_nmea_wind_sensor_init(&nmea, 0.0f);
  using Wind = port::SensorWind<S, WindMix<S>>;
  Simulator<S, Wind> sim;
  if (sim.init(p, table, x0, S(0.01),
               Wind(chutedyn_nmea_wind_sensor_hook(&nmea), port::SensorWindConfig<S>(), mix)) !=
      Status::ok)
    return -2;
  const char* line = "$WIMWV,270.0,T,4.0,M,A*27\r\n";  // 4 m/s from the west
  int failures = 0;
  for (int i = 0; i < 2000; ++i) {
    if (i % 10 == 0 && i < 1000)  // the sensor stops at 10 s: the fallback takes over
      chutedyn_nmea_wind_sensor_feed(&nmea, reinterpret_cast<const std::uint8_t*>(line),
                                     std::strlen(line), static_cast<std::uint64_t>(i) * 10000u);
    failures += sim.step().ok() ? 0 : 1;
  }
  chutedyn_wind_sample samples[2] = {};
  samples[1].timestamp_us = 1000000;
  samples[0].valid = samples[1].valid = 1;
  port::WindLogReplay replay(samples, 2);
  Simulator<S, port::SensorWind<S>> replayed;
  if (replayed.init(p, table, x0, S(0.01),
                    port::SensorWind<S>(replay.hook(), port::SensorWindConfig<S>())) != Status::ok)
    return -3;
  for (int i = 0; i < 300; ++i)
    failures += replayed.step().ok() ? 0 : 1;
  *y1_final = static_cast<double>(sim.state()(state::y1));
  return failures;
}

// The stability analysis (trim, Jacobian, eigen-solver) under the same
// flags: the vertical trim's descent rate and its least stable mode.
template <typename S>
int run_stability(double* descent_m_s, double* least_stable_per_s) {
  using namespace chutedyn;
  const Parameters<S> p = canopy_parameters<S>();
  const AeroTableData<S> table = three_point_table<S>();
  StabilityModel<S> model;
  if (model.init(p, table) != Status::ok) return 1;
  Trim<S> trim;
  if (find_trim(model, S(0), trim) != Status::ok) return 2;
  StateMatrix<S> jac;
  if (linearise(model, trim.state, jac) != Status::ok) return 3;
  ModeSet<S> modes;
  if (modes_of(jac, trim.descent_rate_m_s, p.payload.distance_m, modes) != Status::ok) return 4;
  if (modes.count < 1) return 5;
  *descent_m_s = static_cast<double>(trim.descent_rate_m_s);
  *least_stable_per_s = static_cast<double>(modes.modes[0].real_per_s);
  return 0;
}

}  // namespace

extern "C" int chutedyn_restricted_stability(int use_float, double* descent_m_s,
                                             double* least_stable_per_s) {
  return use_float != 0 ? run_stability<float>(descent_m_s, least_stable_per_s)
                        : run_stability<double>(descent_m_s, least_stable_per_s);
}

extern "C" int chutedyn_restricted_sensor_drop(int use_float, double* y1_final) {
  return use_float != 0 ? run_sensor_drop<float>(y1_final) : run_sensor_drop<double>(y1_final);
}

extern "C" int chutedyn_restricted_descent(int use_float, double* w_final, double* attitude_final) {
  return use_float != 0 ? run_descent<float>(w_final, attitude_final)
                        : run_descent<double>(w_final, attitude_final);
}
