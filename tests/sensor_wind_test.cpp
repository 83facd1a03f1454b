// The wind-sensor adapter: sampling semantics (hold, interpolation, history
// restarts), fault detection, hold-then-fallback, and the log replay.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "chutedyn/port/host/wind_log.hpp"
#include "chutedyn/port/sensor_wind.hpp"
#include "chutedyn/port/wind_log_replay.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

// A sensor whose reading is a function of the time it is asked at.
struct ScriptedSensor {
  std::function<chutedyn_wind_read_result(std::uint64_t, chutedyn_wind_sample&)> script;
  int resets = 0;
  static chutedyn_wind_read_result read(void* c, std::uint64_t now, chutedyn_wind_sample* s) {
    return static_cast<ScriptedSensor*>(c)->script(now, *s);
  }
  static void reset(void* c) { ++static_cast<ScriptedSensor*>(c)->resets; }
  chutedyn_wind_sensor hook() { return {this, &read, &reset}; }
};

chutedyn_wind_sample sample(std::uint64_t t_us, float vx, float vy = 0, float vz = 0,
                            bool valid = true) {
  chutedyn_wind_sample s{};
  s.timestamp_us = t_us;
  s.velocity_earth_m_s[0] = vx;
  s.velocity_earth_m_s[1] = vy;
  s.velocity_earth_m_s[2] = vz;
  s.valid = valid ? 1u : 0u;
  return s;
}

// A sensor sampling every `period_us` an east wind given by the sample's index.
ScriptedSensor periodic(std::uint64_t period_us, std::function<float(std::uint64_t)> vy) {
  ScriptedSensor s;
  s.script = [period_us, vy](std::uint64_t now, chutedyn_wind_sample& out) {
    const std::uint64_t k = now / period_us;
    out = sample(k * period_us, 0, vy(k));
    return CHUTEDYN_WIND_READ_OK;
  };
  return s;
}

template <typename Scalar>
class SensorWindTest : public ::testing::Test {};
TYPED_TEST_SUITE(SensorWindTest, Scalars, );

TYPED_TEST(SensorWindTest, ZeroOrderHoldHoldsThroughTheStepAndRestartsOnAJump) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  // 10 Hz sensor, 100 Hz steps; the wind changes by 1 m/s every sample.
  ScriptedSensor sensor = periodic(100000, [](std::uint64_t k) { return static_cast<float>(k); });
  port::SensorWindConfig<S> c;
  c.mode = port::SampleHold::zero_order_hold;
  Simulator<S, port::SensorWind<S>> sim;
  ASSERT_EQ(
      sim.init(ref.params, ref.table, ref.initial, S(0.01), port::SensorWind<S>(sensor.hook(), c)),
      Status::ok);
  EXPECT_EQ(sensor.resets, 1);  // init() resets the sensor
  int restarts = 0;
  for (int i = 0; i < 100; ++i) {
    const StepResult<S> r = sim.step();
    ASSERT_TRUE(r.ok());
    const bool restarted = (r.flags & step_flag::wind_discontinuity) != 0u;
    // A new value arrives at the steps starting at 0.1, 0.2, ... s (i = 10, 20, ...).
    EXPECT_EQ(restarted, i % 10 == 0 && i > 0) << "step " << i;
    restarts += restarted ? 1 : 0;
    // Held: the same value anywhere inside the step just taken.
    const S t0 = static_cast<S>(i) * S(0.01);
    const Vector3<S> x = Vector3<S>::Zero();
    EXPECT_EQ(d(sim.wind()(t0, x).y()), d(sim.wind()(t0 + S(0.005), x).y()));
    EXPECT_EQ(d(sim.wind()(t0 + S(0.01), x).y()), std::floor(i / 10.0));
  }
  EXPECT_EQ(restarts, 9);
  EXPECT_EQ(sim.wind().health().history_restarts, 9u);
  EXPECT_EQ(sim.wind().health().samples_accepted, 10u);
  // Changes below restart_jump_m_s do not restart.
  c.restart_jump_m_s = S(1.5);
  ASSERT_EQ(
      sim.init(ref.params, ref.table, ref.initial, S(0.01), port::SensorWind<S>(sensor.hook(), c)),
      Status::ok);
  for (int i = 0; i < 100; ++i)
    EXPECT_EQ(sim.step().flags & step_flag::wind_discontinuity, 0u);
}

// "The history is not corrupted by a jump": with the restart, a run through
// a 5 m/s step change of the wind matches a run at an eighth of the step to
// high accuracy; without it (threshold above the jump) the Adams history
// straddles the jump and the error is far larger.
TYPED_TEST(SensorWindTest, RestartAtAJumpKeepsTheIntegrationAccurate) {
  using S = TypeParam;
  const auto ref = load_reference<S>("aeroconical-still-air.json");
  ScriptedSensor sensor;
  sensor.script = [](std::uint64_t now, chutedyn_wind_sample& out) {
    out = now < 1000000 ? sample(0, 0) : sample(1000000, 0, 5);
    return CHUTEDYN_WIND_READ_OK;
  };
  const auto run = [&](S h, S threshold) {
    port::SensorWindConfig<S> c;
    c.mode = port::SampleHold::zero_order_hold;
    c.restart_jump_m_s = threshold;
    Simulator<S, port::SensorWind<S>> sim;
    EXPECT_EQ(
        sim.init(ref.params, ref.table, ref.initial, h, port::SensorWind<S>(sensor.hook(), c)),
        Status::ok);
    const int n = static_cast<int>(std::lround(3.0 / d(h)));
    for (int i = 0; i < n; ++i)
      EXPECT_TRUE(sim.step().ok());
    return sim.state();
  };
  const StateVector<S> fine = run(S(0.00125), S(0));
  const double with_restart = std::abs(d(run(S(0.01), S(0))(state::y1) - fine(state::y1)));
  const double without = std::abs(d(run(S(0.01), S(100))(state::y1) - fine(state::y1)));
  char text[64];
  std::snprintf(text, sizeof text, "%.3e", with_restart);
  this->RecordProperty("y1_error_with_restart_m", text);
  std::snprintf(text, sizeof text, "%.3e", without);
  this->RecordProperty("y1_error_without_restart_m", text);
  EXPECT_LT(with_restart, is_float<S> ? 2e-4 : 2e-6);
  EXPECT_GT(without, 20 * with_restart);
}

TYPED_TEST(SensorWindTest, InterpolationIsContinuousAndNeverRestarts) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  ScriptedSensor sensor = periodic(100000, [](std::uint64_t k) { return static_cast<float>(k); });
  Simulator<S, port::SensorWind<S>> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01),
                     port::SensorWind<S>(sensor.hook(), port::SensorWindConfig<S>())),
            Status::ok);
  double last = 0;
  for (int i = 0; i < 200; ++i) {
    const StepResult<S> r = sim.step();
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.flags & step_flag::wind_discontinuity, 0u);
    EXPECT_EQ(r.flags & port::sensor_flag::fault_mask, 0u);
    const S t0 = static_cast<S>(i) * S(0.01);
    const double here = d(sim.wind()(t0, Vector3<S>::Zero()).y());
    EXPECT_NEAR(here, last, 1e-4) << "continuous at the step boundary, step " << i;
    // Within a sample interval the ramp moves 1 m/s per 0.1 s: 0.1 per step.
    last = d(sim.wind()(t0 + S(0.01), Vector3<S>::Zero()).y());
    EXPECT_LE(std::abs(last - here), 0.1 + 1e-4);
  }
  // One sample interval behind: at t = 1.1 s + the ramp has reached the 1.0 s value (10).
  EXPECT_NEAR(d(sim.wind()(S(2.0), Vector3<S>::Zero()).y()), 19.0, 1e-3);
}

// Every kind of bad sample is caught, counted and flagged; the wind stays
// at the last good value and every step succeeds.
TYPED_TEST(SensorWindTest, BadSamplesAreCaughtAndTheLastGoodValueHeld) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // 100 Hz samples of 2 m/s, with one bad sample at each of these steps.
  ScriptedSensor sensor;
  sensor.script = [nan](std::uint64_t now, chutedyn_wind_sample& out) {
    const std::uint64_t k = now / 10000;
    out = sample(now, 0, 2);
    if (k == 10) out.velocity_earth_m_s[1] = nan;
    if (k == 20) out.velocity_earth_m_s[0] = std::numeric_limits<float>::infinity();
    if (k == 30) out.velocity_earth_m_s[1] = 90;  // above max_speed 75
    if (k == 40) out.velocity_earth_m_s[1] = 4;   // 2 m/s in 10 ms: 200 m/s^2 > 100
    if (k == 50) out.valid = 0;
    if (k == 60) out.timestamp_us = 1;  // older than the last sample
    if (k == 70) return CHUTEDYN_WIND_READ_ERROR;
    return CHUTEDYN_WIND_READ_OK;
  };
  Simulator<S, port::SensorWind<S>> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01),
                     port::SensorWind<S>(sensor.hook(), port::SensorWindConfig<S>())),
            Status::ok);
  const std::uint32_t expected[] = {
      port::sensor_flag::not_finite, port::sensor_flag::not_finite,
      port::sensor_flag::too_large,  port::sensor_flag::rate_exceeded,
      port::sensor_flag::invalid,    port::sensor_flag::time_regressed,
      port::sensor_flag::no_sample};
  for (int i = 0; i < 100; ++i) {
    const StepResult<S> r = sim.step();
    ASSERT_TRUE(r.ok()) << "step " << i;
    const std::uint32_t faults = r.flags & port::sensor_flag::fault_mask;
    if (i % 10 == 0 && i >= 10 && i <= 70) {
      EXPECT_EQ(faults, expected[i / 10 - 1]) << "step " << i;
      EXPECT_TRUE(port::wind_sensor_fault(r.flags));
      EXPECT_NE(r.flags & port::sensor_flag::holding_last_good, 0u) << "step " << i;
    } else if (i > 0) {
      EXPECT_EQ(faults, 0u) << "step " << i;
      EXPECT_FALSE(port::wind_degraded(r.flags)) << "step " << i;
    }
    const Vector3<S> w = sim.wind()(static_cast<S>(i + 1) * S(0.01), Vector3<S>::Zero());
    ASSERT_TRUE(std::isfinite(d(w.sum())));
    if (i >= 2) {
      EXPECT_NEAR(d(w.y()), 2.0, 1e-6) << "step " << i;
    }
  }
  const port::SensorWindHealth& h = sim.wind().health();
  EXPECT_EQ(h.not_finite, 2u);
  EXPECT_EQ(h.too_large, 1u);
  EXPECT_EQ(h.rate_exceeded, 1u);
  EXPECT_EQ(h.invalid, 1u);
  EXPECT_EQ(h.time_regressed, 1u);
  EXPECT_EQ(h.no_sample, 1u);
  EXPECT_EQ(h.samples_accepted, 100u - 7u);
  EXPECT_EQ(h.fallback_steps, 0u);
}

// A sensor that stops: stale after stale_timeout, the last good value held
// until hold_time, then the fallback; fresh data takes over again.
TYPED_TEST(SensorWindTest, StaleSensorHoldsThenFallsBackThenRecovers) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  ScriptedSensor sensor;
  sensor.script = [](std::uint64_t now, chutedyn_wind_sample& out) {
    // 3 m/s east, 20 Hz, silent (repeating its last sample) from 1 s to 5 s.
    const std::uint64_t t = (now >= 1000000 && now < 5000000) ? 950000 : now / 50000 * 50000;
    out = sample(t, 0, 3);
    return CHUTEDYN_WIND_READ_OK;
  };
  port::SensorWindConfig<S> c;
  c.stale_timeout_s = S(0.5);
  c.hold_time_s = S(1.5);
  using Wind = port::SensorWind<S, SteadyWind<S>>;
  Simulator<S, Wind> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01),
                     Wind(sensor.hook(), c, SteadyWind<S>{Vector3<S>(0, -1, 0)})),
            Status::ok);
  int first_stale = -1, first_fallback = -1, first_recovered = -1;
  for (int i = 0; i < 700; ++i) {
    const StepResult<S> r = sim.step();
    ASSERT_TRUE(r.ok());
    const bool stale = (r.flags & port::sensor_flag::stale) != 0u;
    const bool fallback = (r.flags & port::sensor_flag::using_fallback) != 0u;
    const bool holding = (r.flags & port::sensor_flag::holding_last_good) != 0u;
    if (stale && first_stale < 0) first_stale = i;
    if (fallback && first_fallback < 0 && i > 10) first_fallback = i;
    if (first_fallback > 0 && !fallback && first_recovered < 0) first_recovered = i;
    if (first_stale >= 0 && first_fallback < 0) {
      EXPECT_TRUE(holding) << "step " << i;
    }
  }
  // Last new (and good) sample at 0.95 s: stale once more than 0.5 s has
  // passed (the step starting at 1.45 s or the next), fallback once the held
  // value is older than 1.5 s (2.45 s), recovery at the first step that sees
  // a new sample (5.00 s).
  EXPECT_NEAR(first_stale, 145.5, 1);
  EXPECT_NEAR(first_fallback, 245.5, 1);
  EXPECT_EQ(first_recovered, 500);
  // Interpolation mode: the wind ramps to the fallback, then back.
  EXPECT_NEAR(d(sim.wind()(S(7.0), Vector3<S>::Zero()).y()), 3.0, 1e-5);
  ASSERT_EQ(sim.reset(), Status::ok);
  for (int i = 0; i < 300; ++i)
    ASSERT_TRUE(sim.step().ok());
  EXPECT_NEAR(d(sim.wind()(S(3.0), Vector3<S>::Zero()).y()), -1.0, 1e-5);  // the fallback's
}

TYPED_TEST(SensorWindTest, NoSampleYetUsesTheFallback) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  ScriptedSensor sensor;
  sensor.script = [](std::uint64_t, chutedyn_wind_sample&) { return CHUTEDYN_WIND_READ_NO_DATA; };
  Simulator<S, port::SensorWind<S>> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01),
                     port::SensorWind<S>(sensor.hook(), port::SensorWindConfig<S>())),
            Status::ok);
  const StepResult<S> r = sim.step();
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.flags & (port::sensor_flag::no_sample | port::sensor_flag::using_fallback),
            port::sensor_flag::no_sample | port::sensor_flag::using_fallback);
}

TYPED_TEST(SensorWindTest, BadConfigurationIsRefusedAtInit) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S, port::SensorWind<S>> sim;
  chutedyn_wind_sensor none{nullptr, nullptr, nullptr};
  EXPECT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01),
                     port::SensorWind<S>(none, port::SensorWindConfig<S>())),
            Status::sensor_missing_read);
  ScriptedSensor sensor = periodic(10000, [](std::uint64_t) { return 1.0f; });
  // Each field out of its range, and each not finite.
  for (int k = 0; k < 10; ++k) {
    port::SensorWindConfig<S> c;
    const S infinite = std::numeric_limits<S>::infinity();
    if (k == 0) c.max_speed_m_s = 0;
    if (k == 1) c.stale_timeout_s = std::numeric_limits<S>::quiet_NaN();
    if (k == 2) c.hold_time_s = S(-1);
    if (k == 3) c.max_rate_m_s2 = -S(1);
    if (k == 4) c.restart_jump_m_s = S(-1);
    if (k == 5) c.max_speed_m_s = infinite;
    if (k == 6) c.max_rate_m_s2 = infinite;
    if (k == 7) c.stale_timeout_s = 0;
    if (k == 8) c.hold_time_s = infinite;
    if (k == 9) c.restart_jump_m_s = infinite;
    EXPECT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01),
                       port::SensorWind<S>(sensor.hook(), c)),
              Status::sensor_config_invalid)
        << k;
  }
  EXPECT_NE(std::string(status_name(Status::sensor_config_invalid)).find("stale_timeout"),
            std::string::npos);
}

TEST(WindLogTest, ParsesAndReportsBadLinesByNumber) {
  const std::string text =
      "# recorded 2026-11-30\n"
      "t,vx,vy,vz,valid\r\n"
      "0.0,1,2,0,1\n"
      "0.1,1.1,2,0,1\n"
      "\n"
      "0.2,abc,2,0,1\n"
      "0.3,1,2,0\n"
      "0.25,nan,2,0,1\n"
      "0.2,1,2,0,1\n"
      "0.4,1,2,0,2\n"
      "0.5,1,2,0,0\n";
  port::host::WindLog log;
  ASSERT_TRUE(port::host::parse_wind_log(text, log));
  ASSERT_EQ(log.samples.size(), 4u);
  EXPECT_EQ(log.samples[1].timestamp_us, 100000u);
  EXPECT_TRUE(std::isnan(log.samples[2].velocity_earth_m_s[0]));  // recorded NaN kept
  EXPECT_EQ(log.samples[3].valid, 0u);
  ASSERT_EQ(log.problems.size(), 4u);
  EXPECT_EQ(log.problems[0].line, 6u);
  EXPECT_EQ(log.problems[0].message, "not a number");
  EXPECT_EQ(log.problems[1].line, 7u);
  EXPECT_EQ(log.problems[2].line, 9u);
  EXPECT_EQ(log.problems[2].message,
            "time must increase from line to line by at least 1 microsecond");
  EXPECT_EQ(log.problems[3].line, 10u);
  EXPECT_FALSE(port::host::parse_wind_log("time,u,v,w\n0,1,2,3\n", log));
  EXPECT_EQ(log.problems.back().line, 1u);
  std::string error;
  EXPECT_FALSE(port::host::load_wind_log("/nonexistent/wind.csv", log, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos);
}

// Issue 20, items 8 and 13: times the microsecond timestamps cannot hold
// apart or at all, hexadecimal numbers, and files that cannot be read whole.
TEST(WindLogTest, TimesNumbersAndFilesAreCheckedToTheMicrosecond) {
  port::host::WindLog log;
  ASSERT_TRUE(port::host::parse_wind_log(
      "t,vx,vy,vz\n1e-7,1,0,0\n2e-7,2,0,0\n3e-6,3,0,0\n9.3e12,4,0,0\n4e-6,0x5,0,0\n", log));
  ASSERT_EQ(log.samples.size(), 2u);  // 1e-7 s (0 us) and 3e-6 s
  EXPECT_EQ(log.samples[0].timestamp_us, 0u);
  EXPECT_EQ(log.samples[1].timestamp_us, 3u);
  ASSERT_EQ(log.problems.size(), 3u);
  EXPECT_EQ(log.problems[0].line, 3u);  // 2e-7 s is the same microsecond as 1e-7
  EXPECT_NE(log.problems[0].message.find("at least 1 microsecond"), std::string::npos);
  EXPECT_EQ(log.problems[1].line, 5u);  // 9.3e12 s: beyond the limit, no overflow
  EXPECT_NE(log.problems[1].message.find("<= 1e9 s"), std::string::npos);
  EXPECT_EQ(log.problems[2].message, "not a number");  // 0x5
  // A trailing comma is an empty cell, a negative, infinite or NaN time
  // refused; an empty log or one of comments only has no header; a file
  // that is not a log names its path and line.
  ASSERT_TRUE(port::host::parse_wind_log(
      "t,vx,vy,vz\n0,1,0,0,\n-1,1,0,0\ninf,1,0,0\nnan,1,0,0\n,1,0,0\n1,1,0,0\n", log));
  ASSERT_EQ(log.samples.size(), 1u);
  ASSERT_EQ(log.problems.size(), 5u);
  EXPECT_EQ(log.problems[0].message, "expected 4 comma-separated values");
  for (std::size_t k = 1; k < 4; ++k)
    EXPECT_NE(log.problems[k].message.find("time must be finite"), std::string::npos) << k;
  EXPECT_EQ(log.problems[4].message, "not a number");
  EXPECT_FALSE(port::host::parse_wind_log("", log));
  EXPECT_NE(log.problems.back().message.find("empty log"), std::string::npos);
  EXPECT_FALSE(port::host::parse_wind_log("# only a comment\n\n", log));
  EXPECT_NE(log.problems.back().message.find("empty log"), std::string::npos);
  std::string error;
  const std::string not_a_log = test::case_path("aeroconical.csv");
  EXPECT_FALSE(port::host::load_wind_log(not_a_log, log, error));
  EXPECT_EQ(error, not_a_log + ":1: expected the header t,vx,vy,vz[,valid]") << error;
  EXPECT_FALSE(port::host::load_wind_log("/dev/zero", log, error));
  EXPECT_NE(error.find("larger than 64 MiB"), std::string::npos) << error;
  EXPECT_FALSE(port::host::load_wind_log("/proc/self/mem", log, error));
  EXPECT_NE(error.find("read error"), std::string::npos) << error;
  EXPECT_FALSE(port::host::load_wind_log("/", log, error));
  EXPECT_NE(error.find("is a folder"), std::string::npos) << error;
}

TEST(WindLogTest, ReplayReturnsTheLatestSampleAtOrBeforeNow) {
  const chutedyn_wind_sample samples[] = {sample(100000, 1), sample(200000, 2), sample(500000, 5)};
  port::WindLogReplay replay(samples, 3);
  chutedyn_wind_sensor hook = replay.hook();
  chutedyn_wind_sample s{};
  EXPECT_EQ(hook.read(hook.context, 50000, &s), CHUTEDYN_WIND_READ_NO_DATA);
  ASSERT_EQ(hook.read(hook.context, 100000, &s), CHUTEDYN_WIND_READ_OK);
  EXPECT_EQ(s.velocity_earth_m_s[0], 1.0f);
  ASSERT_EQ(hook.read(hook.context, 499999, &s), CHUTEDYN_WIND_READ_OK);
  EXPECT_EQ(s.timestamp_us, 200000u);  // a gap: the same sample again
  ASSERT_EQ(hook.read(hook.context, 9000000, &s), CHUTEDYN_WIND_READ_OK);
  EXPECT_EQ(s.velocity_earth_m_s[0], 5.0f);
  hook.reset(hook.context);
  EXPECT_EQ(hook.read(hook.context, 50000, &s), CHUTEDYN_WIND_READ_NO_DATA);
}

}  // namespace
}  // namespace chutedyn::test
