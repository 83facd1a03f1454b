// Cost of the wind models once per step and per evaluation, per scalar:
// what a turbulent or sensor-fed step adds to a still-air one.
//
//   build/bench/chutedyn_bench "[wind]"
#define CATCH_CONFIG_ENABLE_BENCHMARKING
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "chutedyn/chutedyn.hpp"
#include "chutedyn/port/nmea_mwv.h"
#include "chutedyn/port/sensor_wind.hpp"

namespace {

using namespace chutedyn;

template <typename S>
void wind_benchmarks(const char* name) {
  StateVector<S> y = StateVector<S>::Zero();
  y(state::z1) = S(-150);
  const WindStepContext<S> ctx{&y, S(8)};
  DrydenConfig<S> dc;
  dc.w20_m_s = dryden_w20_m_s<S>(TurbulenceLevel::moderate);
  dc.origin_altitude_m = S(100);
  DrydenTurbulence<S> dryden(dc);
  S t = 0;
  BENCHMARK(std::string("Dryden begin_step and end_step ") + name) {
    t += S(0.01);
    const std::uint32_t flags = dryden.begin_step(t, S(0.01), ctx);
    dryden.end_step(true);
    return flags;
  };
  BENCHMARK(std::string("Dryden evaluation ") + name) {
    return dryden(t + S(0.005), Vector3<S>::Zero()).x();
  };
  WindProfile<S> profile;
  for (int i = 0; i < 40; ++i)
    REQUIRE(profile.add_point(S(25) * static_cast<S>(i),
                              Vector3<S>(S(0.1) * static_cast<S>(i), S(2), 0)) == Status::ok);
  S z = 0;
  std::uint32_t flags = 0;
  BENCHMARK(std::string("profile evaluation (40 points) ") + name) {
    z = z < S(-900) ? S(0) : z - S(7.3);
    return profile(S(0), Vector3<S>(0, 0, z), flags).x();
  };
  chutedyn_nmea_wind_sensor nmea;
  chutedyn_nmea_wind_sensor_init(&nmea, 0.0f);
  const char* line = "$WIMWV,270.0,T,4.0,M,A*27\r\n";
  chutedyn_nmea_wind_sensor_feed(&nmea, reinterpret_cast<const std::uint8_t*>(line), 27, 0);
  port::SensorWind<S> sensor(chutedyn_nmea_wind_sensor_hook(&nmea), port::SensorWindConfig<S>());
  sensor.reset();
  std::uint64_t k = 0;
  BENCHMARK(std::string("sensor adapter begin_step and end_step (new sample every 10th) ") + name) {
    ++k;
    if (k % 10 == 0) nmea.latest.timestamp_us = k * 10000u;
    const std::uint32_t sensor_flags = sensor.begin_step(static_cast<S>(k) * S(0.01), S(0.01), ctx);
    sensor.end_step(true);
    return sensor_flags;
  };
  chutedyn_nmea_parser parser;
  chutedyn_nmea_init(&parser);
  BENCHMARK("NMEA parser, one 27-byte MWV sentence") {
    chutedyn_mwv m;
    int events = 0;
    for (int i = 0; i < 27; ++i)
      events += chutedyn_nmea_feed(&parser, static_cast<std::uint8_t>(line[i]), &m);
    return events;
  };
}

}  // namespace

TEST_CASE("wind models", "[.][benchmark][wind]") {
  wind_benchmarks<float>("float");
  wind_benchmarks<double>("double");
}
