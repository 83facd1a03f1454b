// Snapshots, the wind input and telemetry (issue 6): restoring and stepping
// repeats a run bit for bit, with turbulence and with a sensor adapter; a
// buffer that is wrong in any way changes nothing; the wind input's hold
// and ramp modes; the telemetry frame agrees with the simulator.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <vector>

#include "chutedyn/port/sensor_wind.hpp"
#include "chutedyn/port/wind_log_replay.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename S>
class SnapshotTest : public ::testing::Test {};
TYPED_TEST_SUITE(SnapshotTest, Scalars, );

template <typename S>
WindMix<S> turbulent_mix(std::uint64_t seed) {
  WindMix<S> mix;
  DrydenConfig<S> dc;
  dc.seed = seed;
  dc.w20_m_s = dryden_w20_m_s<S>(TurbulenceLevel::severe);
  dc.origin_altitude_m = S(300);
  EXPECT_EQ(mix.set_dryden(DrydenTurbulence<S>(dc)), Status::ok);
  mix.add_steady(Vector3<S>(3, 1, 0));
  EXPECT_EQ(mix.add_one_minus_cosine_gust(OneMinusCosineGust<S>::make(
                S(4), S(1), S(6), Vector3<S>(0, 1, 0), GustShape::pulse)),
            Status::ok);
  return mix;
}

template <class Sim>
std::vector<typename Sim::State> run(Sim& sim, int steps) {
  std::vector<typename Sim::State> out;
  for (int i = 0; i < steps; ++i) {
    EXPECT_TRUE(sim.step().ok());
    out.push_back(sim.state());
  }
  return out;
}

TYPED_TEST(SnapshotTest, RestoreAndStepRepeatsATurbulentRunBitForBit) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  using Sim = Simulator<S, WindMix<S>>;
  Sim sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), turbulent_mix<S>(7)), Status::ok);
  run(sim, 500);
  std::array<unsigned char, 4096> buffer{};
  std::size_t written = 0;
  ASSERT_EQ(sim.snapshot(buffer.data(), buffer.size(), &written), Status::ok);
  EXPECT_EQ(written, sim.snapshot_size());
  const StateVector<S> estimate_then = sim.error_estimate();
  ASSERT_GT(estimate_then.maxCoeff(), S(0));
  const auto first = run(sim, 700);  // through the gust at 6 s
  const Telemetry<S> first_frame = sim.telemetry();

  ASSERT_EQ(sim.restore(buffer.data(), written), Status::ok);
  EXPECT_EQ(sim.step_count(), 500u);
  // The estimate is computed on request from what the snapshot carries.
  EXPECT_TRUE(same_bits<S>(sim.error_estimate(), estimate_then));
  const auto again = run(sim, 700);
  for (std::size_t i = 0; i < first.size(); ++i)
    ASSERT_TRUE(same_bits<S>(first[i], again[i])) << "step " << 500 + i;
  const Telemetry<S> again_frame = sim.telemetry();
  EXPECT_EQ(std::memcmp(&first_frame, &again_frame, sizeof first_frame), 0);

  // A second simulator set up the same way: the snapshot carries the
  // generator's state, so the run is the original one wherever the second
  // simulator had got to. One with another seed is configured differently
  // (its reset() would start another sequence): refused.
  Sim reseeded;
  ASSERT_EQ(reseeded.init(ref.params, ref.table, ref.initial, S(0.01), turbulent_mix<S>(99)),
            Status::ok);
  EXPECT_EQ(reseeded.restore(buffer.data(), written), Status::snapshot_config_mismatch);
  Sim other;
  ASSERT_EQ(other.init(ref.params, ref.table, ref.initial, S(0.01), turbulent_mix<S>(7)),
            Status::ok);
  run(other, 123);
  ASSERT_EQ(other.restore(buffer.data(), written), Status::ok);
  const auto third = run(other, 700);
  for (std::size_t i = 0; i < first.size(); ++i)
    ASSERT_TRUE(same_bits<S>(first[i], third[i])) << "step " << 500 + i;
}

TYPED_TEST(SnapshotTest, ASnapshotDuringTheStartUpResumesTheStartUp) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  run(sim, 2);  // two RK4 steps of the start-up
  ASSERT_TRUE(sim.in_startup());
  std::array<unsigned char, 2048> buffer{};
  std::size_t written = 0;
  ASSERT_EQ(sim.snapshot(buffer.data(), buffer.size(), &written), Status::ok);
  const auto first = run(sim, 10);
  ASSERT_EQ(sim.restore(buffer.data(), written), Status::ok);
  EXPECT_TRUE(sim.in_startup());
  const auto again = run(sim, 10);
  for (std::size_t i = 0; i < first.size(); ++i)
    ASSERT_TRUE(same_bits<S>(first[i], again[i]));
}

TYPED_TEST(SnapshotTest, SensorAdapterStateIsPartOfTheSnapshot) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  std::vector<chutedyn_wind_sample> log(400);
  for (std::size_t k = 0; k < log.size(); ++k) {
    log[k] = chutedyn_wind_sample{};
    log[k].timestamp_us = k * 50000;  // 20 Hz
    log[k].velocity_earth_m_s[0] = static_cast<float>(k % 13) * 0.5f;
    log[k].valid = (k % 37 == 5) ? 0 : 1;  // an invalid sample now and then
  }
  port::WindLogReplay replay(log.data(), log.size());
  using Wind = port::SensorWind<S>;
  Simulator<S, Wind> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01),
                     Wind(replay.hook(), port::SensorWindConfig<S>())),
            Status::ok);
  run(sim, 300);
  std::array<unsigned char, 4096> buffer{};
  std::size_t written = 0;
  ASSERT_EQ(sim.snapshot(buffer.data(), buffer.size(), &written), Status::ok);
  const port::SensorWindHealth health = sim.wind().health();
  const auto first = run(sim, 500);
  ASSERT_EQ(sim.restore(buffer.data(), written), Status::ok);
  EXPECT_EQ(sim.wind().health().samples_accepted, health.samples_accepted);
  EXPECT_EQ(sim.wind().health().invalid, health.invalid);
  // The sensor behind the hook is the caller's: a log replay rewinds and
  // then reads by time, so it gives the restored time its samples again.
  const chutedyn_wind_sensor hook = replay.hook();
  hook.reset(hook.context);
  const auto again = run(sim, 500);
  for (std::size_t i = 0; i < first.size(); ++i)
    ASSERT_TRUE(same_bits<S>(first[i], again[i]));
}

TYPED_TEST(SnapshotTest, EveryRefusalLeavesTheSimulatorUnchanged) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  run(sim, 50);
  std::array<unsigned char, 2048> good{};
  std::size_t size = 0;
  EXPECT_EQ(sim.snapshot(good.data(), 100, &size), Status::snapshot_buffer_too_small);
  EXPECT_EQ(size, 0u);
  ASSERT_EQ(sim.snapshot(good.data(), good.size(), &size), Status::ok);
  run(sim, 50);
  const StateVector<S> now = sim.state();
  const std::uint64_t steps = sim.step_count();

  const auto refused = [&](auto&& damage, Status expected) {
    std::array<unsigned char, 2048> bad = good;
    std::size_t n = size;
    damage(bad, n);
    EXPECT_EQ(sim.restore(bad.data(), n), expected) << status_name(expected);
    EXPECT_TRUE(same_bits<S>(sim.state(), now));
    EXPECT_EQ(sim.step_count(), steps);
  };
  using Buf = std::array<unsigned char, 2048>;
  refused([](Buf& b, std::size_t&) { b[1] ^= 1u; }, Status::snapshot_not_a_snapshot);
  refused([](Buf&, std::size_t& n) { n = 31; }, Status::snapshot_not_a_snapshot);
  refused([](Buf& b, std::size_t&) { b[4] = snapshot_format::kVersion + 1; },
          Status::snapshot_version_unsupported);
  refused([](Buf& b, std::size_t&) { b[6] = sizeof(S) == 4 ? 8 : 4; },
          Status::snapshot_platform_mismatch);
  refused([](Buf& b, std::size_t&) { b[7] = snapshot_format::kBigEndian + 1; },
          Status::snapshot_platform_mismatch);
  refused([](Buf& b, std::size_t&) { b[20] ^= 0x10u; }, Status::snapshot_config_mismatch);
  refused([](Buf&, std::size_t& n) { n -= 1; }, Status::snapshot_corrupt);
  refused([](Buf&, std::size_t& n) { n += 1; }, Status::snapshot_corrupt);
  refused([](Buf& b, std::size_t& n) { b[n / 2] ^= 0x80u; }, Status::snapshot_corrupt);
  // The header's reserved bytes (24 to 31, outside the CRC) must be zero.
  for (std::size_t at : {24u, 31u})
    refused([at](Buf& b, std::size_t&) { b[at] = 1u; }, Status::snapshot_corrupt);
  // Right CRC, wrong values: an infinite state and a history count of 9.
  const auto recrc = [](Buf& b, std::size_t n) {
    const std::uint32_t crc = snapshot_format::crc32(b.data() + 32, n - 32);
    std::memcpy(b.data() + 12, &crc, 4);
  };
  refused(
      [&](Buf& b, std::size_t& n) {
        const S inf = std::numeric_limits<S>::infinity();
        std::memcpy(b.data() + 32 + 8 + sizeof(S) + 2 * sizeof(S), &inf, sizeof(S));
        recrc(b, n);
      },
      Status::snapshot_value_invalid);
  refused(
      [&](Buf& b, std::size_t& n) {
        // steps, sign, y, compensation, estimate basis (3 x 12),
        // diagnostics (2 + 12), status, flags (2 x u32): then the history
        // count.
        const std::size_t at = 32 + 8 + sizeof(S) * (1 + 36 + 14) + 8;
        const int nine = 9;
        std::memcpy(b.data() + at, &nine, sizeof nine);
        recrc(b, n);
      },
      Status::snapshot_value_invalid);
  refused(
      [&](Buf& b, std::size_t& n) {
        // After the count, five derivatives, then the last step's kind
        // (0, 1 or 2).
        const std::size_t at = 32 + 8 + sizeof(S) * (1 + 36 + 14) + 8 + 4 + 5 * 12 * sizeof(S);
        const int three = 3;
        std::memcpy(b.data() + at, &three, sizeof three);
        recrc(b, n);
      },
      Status::snapshot_value_invalid);

  // Another configuration: a different step, a different table.
  Simulator<S> other;
  ASSERT_EQ(other.init(ref.params, ref.table, ref.initial, S(0.02)), Status::ok);
  EXPECT_EQ(other.restore(good.data(), size), Status::snapshot_config_mismatch);
  AeroTableData<S> table;
  for (std::size_t i = 0; i < ref.table.count; ++i)
    ASSERT_EQ(table.add_point(ref.table.alpha_rad[i], ref.table.cl[i],
                              ref.table.cd[i] + (i == 3 ? S(0.001) : S(0)), ref.table.cm_apex[i]),
              Status::ok);
  ASSERT_EQ(other.init(ref.params, table, ref.initial, S(0.01)), Status::ok);
  EXPECT_EQ(other.restore(good.data(), size), Status::snapshot_config_mismatch);
  // Another wind type.
  Simulator<S, SteadyWind<S>> steady;
  ASSERT_EQ(steady.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  EXPECT_EQ(steady.restore(good.data(), size), Status::snapshot_config_mismatch);
  // The same configuration started elsewhere is accepted.
  InitialState<S> elsewhere = ref.initial;
  elsewhere.z1_m = S(-2000);
  ASSERT_EQ(other.init(ref.params, ref.table, elsewhere, S(0.01)), Status::ok);
  EXPECT_EQ(other.restore(good.data(), size), Status::ok);
  Simulator<S> fresh;
  EXPECT_EQ(fresh.restore(good.data(), size), Status::not_initialised);
  EXPECT_EQ(fresh.snapshot(good.data(), good.size()), Status::not_initialised);
}

// Hold: a changed sample restarts the history (that step is an RK4 step);
// the same sample does not. Ramp: never restarts, and the wind inside the
// step goes linearly from the last sample to the new one.
TYPED_TEST(SnapshotTest, WindInputHoldAndRamp) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S, InputWind<S>> hold, ramp;
  ASSERT_EQ(
      hold.init(ref.params, ref.table, ref.initial, S(0.01), InputWind<S>(WindInputMode::hold)),
      Status::ok);
  ASSERT_EQ(
      ramp.init(ref.params, ref.table, ref.initial, S(0.01), InputWind<S>(WindInputMode::ramp)),
      Status::ok);
  int hold_restarts = 0, ramp_restarts = 0;
  for (int i = 0; i < 100; ++i) {
    const Vector3<S> sample(S(i / 10), 0, 0);  // changes every 10 steps
    hold.wind().set_sample(sample);
    ramp.wind().set_sample(sample);
    const StepResult<S> a = hold.step();
    const StepResult<S> b = ramp.step();
    ASSERT_TRUE(a.ok() && b.ok());
    hold_restarts += (a.flags & step_flag::history_restarted) != 0u ? 1 : 0;
    ramp_restarts += (b.flags & step_flag::history_restarted) != 0u ? 1 : 0;
  }
  EXPECT_EQ(hold_restarts, 9);  // at steps 10, 20, ..., 90
  EXPECT_EQ(ramp_restarts, 0);

  InputWind<S> w(WindInputMode::ramp);
  w.set_sample(Vector3<S>(2, 0, 0));
  w.reset();
  const WindStepContext<S> c{};
  EXPECT_EQ(w.begin_step(S(1), S(0.5), c), 0u);  // first step: constant at the sample
  EXPECT_EQ(w(S(1.25), Vector3<S>::Zero()).x(), S(2));
  w.end_step(true);
  w.set_sample(Vector3<S>(4, 0, 0));
  EXPECT_EQ(w.begin_step(S(1.5), S(0.5), c), 0u);
  EXPECT_EQ(w(S(1.5), Vector3<S>::Zero()).x(), S(2));
  EXPECT_EQ(w(S(1.75), Vector3<S>::Zero()).x(), S(3));
  EXPECT_EQ(w(S(2.0), Vector3<S>::Zero()).x(), S(4));
  // The step failed; tried again with another sample it still starts from 2.
  w.end_step(false);
  w.set_sample(Vector3<S>(6, 0, 0));
  EXPECT_EQ(w.begin_step(S(1.5), S(0.5), c), 0u);
  EXPECT_EQ(w(S(1.5), Vector3<S>::Zero()).x(), S(2));
  EXPECT_EQ(w(S(2.0), Vector3<S>::Zero()).x(), S(6));
  w.end_step(true);
  // A NaN sample is refused and changes nothing.
  w.set_sample(Vector3<S>(std::numeric_limits<S>::quiet_NaN(), 0, 0));
  EXPECT_EQ(w.begin_step(S(2.0), S(0.5), c), step_flag::wind_not_finite);
  w.end_step(false);
  EXPECT_EQ(w(S(2.0), Vector3<S>::Zero()).x(), S(6));
  InputWind<S> bad(static_cast<WindInputMode>(5));
  EXPECT_EQ(bad.validate(), Status::wind_mode_invalid);
}

// A NaN sample fails the step and keeps everything, history included (the
// next steps are not start-up steps) and the result is what a run without
// the bad sample gives.
TYPED_TEST(SnapshotTest, ABadWindSampleLosesNothing) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S, InputWind<S>> a, b;
  for (auto* sim : {&a, &b})
    ASSERT_EQ(
        sim->init(ref.params, ref.table, ref.initial, S(0.01), InputWind<S>(WindInputMode::hold)),
        Status::ok);
  for (int i = 0; i < 200; ++i) {
    const Vector3<S> sample(S(1 + (i / 50)), S(0.5), 0);
    if (i == 120) {
      a.wind().set_sample(Vector3<S>(0, std::numeric_limits<S>::quiet_NaN(), 0));
      const StepResult<S> r = a.step();
      EXPECT_EQ(r.status, Status::wind_not_finite);
      EXPECT_EQ(a.telemetry().status, static_cast<std::uint32_t>(Status::wind_not_finite));
      EXPECT_FALSE(a.in_startup());
    }
    a.wind().set_sample(sample);
    b.wind().set_sample(sample);
    ASSERT_TRUE(a.step().ok());
    ASSERT_TRUE(b.step().ok());
  }
  EXPECT_TRUE(same_bits<S>(a.state(), b.state()));
}

TYPED_TEST(SnapshotTest, TelemetryAgreesWithTheSimulator) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), StillAir<S>(), S(2)), Status::ok);
  EXPECT_EQ(sim.telemetry().status, 0u);
  run(sim, 1234);
  const Telemetry<S> f = sim.telemetry();
  EXPECT_EQ(f.step_count, 1234u);
  EXPECT_NEAR(f.time_s, 2.0 + 12.34, 1e-12 + 1234 * 1e-9);
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(f.state[i], sim.state()(i));
  const Outputs<S> o = sim.outputs();
  EXPECT_EQ(f.attitude_rad, o.attitude_rad);
  EXPECT_EQ(f.alpha_c_rad, o.air.alpha_c_rad);
  EXPECT_EQ(f.alpha_p_rad, o.air.alpha_p_rad());
  EXPECT_EQ(f.airspeed_c_m_s, o.air.airspeed_c_m_s());
  EXPECT_EQ(f.force_body_n[2], o.air.force_body_n.z());
  EXPECT_EQ(f.moment_body_n_m[1], o.air.moment_body_n_m.y());
  EXPECT_EQ(f.max_error_estimate, sim.error_estimate().maxCoeff());
  EXPECT_EQ(f.status, 0u);
  // Weight is part of the force: in the descent it nearly balances the
  // aerodynamic force, so |F| is a fraction of the weight.
  const double weight = (d(ref.params.canopy.mass_kg) + d(ref.params.payload.mass_kg)) * 9.80665;
  const double f_norm = std::sqrt(d(f.force_body_n[0]) * d(f.force_body_n[0]) +
                                  d(f.force_body_n[1]) * d(f.force_body_n[1]) +
                                  d(f.force_body_n[2]) * d(f.force_body_n[2]));
  EXPECT_LT(f_norm / weight, 0.5);
  EXPECT_GT(f.airspeed_c_m_s, S(5));
}

}  // namespace
}  // namespace chutedyn::test
