// A failed step changes nothing, for every wind source and port adapter: a
// simulator that meets a failing step and then goes on is, bit for bit, the
// twin that never met it: right after the failure its state, history and
// wind source's bytes are what they were, and every state after is the
// twin's (its last snapshot too). The failure comes from the wind itself (a
// non-finite evaluation in the middle of the step, after the source's
// begin_step has run) or, for the caller-fed source, from a sample.
#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <utility>
#include <vector>

#include "chutedyn/port/sensor_wind.hpp"
#include "chutedyn/port/wind_log_replay.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename S>
class FailedStepTest : public ::testing::Test {};
TYPED_TEST_SUITE(FailedStepTest, Scalars, );

// Any source W whose evaluations turn to NaN while `glitch` is set, its
// hooks (begin_step, end_step, snapshots) W's own.
template <class W>
struct Glitching : W {
  using Scalar = typename W::scalar_for_test;
  bool glitch = false;
  Glitching() = default;
  explicit Glitching(const W& w) : W(w) {}
  Vector3<Scalar> operator()(Scalar t_s, const Vector3<Scalar>& x, std::uint32_t& flags) const {
    const Vector3<Scalar> v = wind_at(static_cast<const W&>(*this), t_s, x, flags);
    return glitch ? Vector3<Scalar>::Constant(std::numeric_limits<Scalar>::quiet_NaN()) : v;
  }
};

// Gives a wind type the scalar the wrapper needs.
template <class W, typename S>
struct Named : W {
  using scalar_for_test = S;
  using W::W;
  Named() = default;
  Named(const W& w) : W(w) {}  // NOLINT(google-explicit-constructor): the tests' shorthand
};

template <class Sim>
std::vector<unsigned char> snapshot_bytes(const Sim& sim) {
  std::vector<unsigned char> bytes(sim.snapshot_size());
  std::size_t written = 0;
  EXPECT_EQ(sim.snapshot(bytes.data(), bytes.size(), &written), Status::ok);
  EXPECT_EQ(written, bytes.size());
  return bytes;
}

// The wind source's own dynamic state, as a snapshot holds it.
template <class Sim>
std::vector<unsigned char> wind_bytes(Sim& sim) {
  StateSizer sizer;
  wind_serialize_state(sim.wind(), sizer);
  std::vector<unsigned char> bytes(sizer.size());
  StateWriter writer(bytes.data(), bytes.size());
  wind_serialize_state(sim.wind(), writer);
  return bytes;
}

// Steps `twin` and `sim` (initialised alike) `before` times, makes one step
// of `sim` fail through `spoil` (`mend` undoes what spoil changed), then
// steps both `after` times: the same bits throughout. feed(sim, k) runs
// before every step k.
template <typename S, class Sim, class Feed, class Spoil, class Mend>
void expect_the_failure_changes_nothing(Sim& twin, Sim& sim, Feed feed, Spoil spoil, Mend mend,
                                        int before = 150, int after = 150) {
  for (int k = 0; k < before; ++k) {
    feed(twin, k);
    feed(sim, k);
    ASSERT_TRUE(twin.step().ok()) << k;
    ASSERT_TRUE(sim.step().ok()) << k;
  }
  feed(sim, before);
  const std::vector<unsigned char> wind = wind_bytes(sim);
  const StateVector<S> state = sim.state(), estimate = sim.error_estimate();
  const std::uint64_t steps = sim.step_count();
  spoil(sim);
  const StepResult<S> failed = sim.step();
  ASSERT_FALSE(failed.ok());
  mend(sim);
  // The failure is reported (last_result(), the telemetry's status) and
  // changes nothing else: the state, its history, the wind source.
  EXPECT_EQ(sim.last_result().status, failed.status);
  EXPECT_TRUE(same_bits<S>(sim.state(), state));
  EXPECT_EQ(sim.step_count(), steps);
  EXPECT_TRUE(same_bits<S>(sim.error_estimate(), estimate));
  EXPECT_TRUE(wind_bytes(sim) == wind) << "the failed step changed the wind source";
  for (int k = before; k < before + after; ++k) {
    feed(twin, k);
    feed(sim, k);
    const StepResult<S> a = twin.step(), b = sim.step();
    ASSERT_TRUE(a.ok() && b.ok()) << k;
    EXPECT_EQ(a.flags, b.flags) << k;
    ASSERT_TRUE(same_bits<S>(twin.state(), sim.state())) << "step " << k;
  }
  EXPECT_TRUE(snapshot_bytes(sim) == snapshot_bytes(twin));
}

// The failure made by a glitching evaluation, for a source W.
template <typename S, class W>
void expect_a_glitch_changes_nothing(const W& wind) {
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  using Source = Glitching<Named<W, S>>;
  Simulator<S, Source> twin, sim;
  const Source source{Named<W, S>(wind)};
  ASSERT_EQ(twin.init(ref.params, ref.table, ref.initial, S(0.01), source), Status::ok);
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), source), Status::ok);
  expect_the_failure_changes_nothing<S>(
      twin, sim, [](auto&, int) {}, [](auto& s) { s.wind().glitch = true; },
      [](auto& s) { s.wind().glitch = false; });
}

template <typename S>
DrydenTurbulence<S> severe_turbulence(std::uint64_t seed) {
  DrydenConfig<S> dc;
  dc.seed = seed;
  dc.w20_m_s = dryden_w20_m_s<S>(TurbulenceLevel::severe);
  dc.origin_altitude_m = S(300);
  return DrydenTurbulence<S>(dc);
}

TYPED_TEST(FailedStepTest, EveryLibraryWindSourceKeepsItsState) {
  using S = TypeParam;
  SCOPED_TRACE("steady");
  expect_a_glitch_changes_nothing<S>(SteadyWind<S>{Vector3<S>(3, 1, 0)});
  {
    SCOPED_TRACE("profile");
    WindProfile<S> profile;
    ASSERT_EQ(profile.add_point(S(0), Vector3<S>(1, 0, 0)), Status::ok);
    ASSERT_EQ(profile.add_point(S(500), Vector3<S>(5, 2, 0)), Status::ok);
    expect_a_glitch_changes_nothing<S>(profile);
  }
  {
    SCOPED_TRACE("gusts");
    expect_a_glitch_changes_nothing<S>(
        HalfSineGust<S>::make(S(1), S(1), S(1), Vector3<S>(0, 1, 0)));
    expect_a_glitch_changes_nothing<S>(
        OneMinusCosineGust<S>::make(S(1), S(1), S(1), Vector3<S>(0, 1, 0), GustShape::pulse));
  }
  {
    SCOPED_TRACE("Dryden");
    expect_a_glitch_changes_nothing<S>(severe_turbulence<S>(7));
  }
  {
    SCOPED_TRACE("sum");
    expect_a_glitch_changes_nothing<S>(WindSum<S, SteadyWind<S>, DrydenTurbulence<S>>(
        SteadyWind<S>{Vector3<S>(2, 0, 0)}, severe_turbulence<S>(3)));
  }
  {
    SCOPED_TRACE("mix");
    WindMix<S> mix;
    ASSERT_EQ(mix.set_dryden(severe_turbulence<S>(5)), Status::ok);
    mix.add_steady(Vector3<S>(3, 1, 0));
    ASSERT_EQ(mix.add_one_minus_cosine_gust(OneMinusCosineGust<S>::make(
                  S(1), S(1), S(2), Vector3<S>(0, 1, 0), GustShape::pulse)),
              Status::ok);
    expect_a_glitch_changes_nothing<S>(mix);
  }
}

// The caller-fed source, both modes: a NaN sample, refused by the source
// itself, and the glitch of 1e6 m/s held through the step, which the
// model cannot fly through. (Ramped, the glitch is reached only at the
// step's end and that step is flown: no failure to test there.)
TYPED_TEST(FailedStepTest, TheCallerFedWindKeepsTheSamplesOfTheLastGoodStep) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  const auto sample = [](int k) { return Vector3<S>(S(0.02) * static_cast<S>(k % 40), S(1), 0); };
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const std::pair<WindInputMode, S> bad_samples[] = {
      {WindInputMode::ramp, nan}, {WindInputMode::hold, nan}, {WindInputMode::hold, S(1e6)}};
  for (const auto& bad_sample : bad_samples) {
    // (Named copies: clang 14 lets no lambda capture a structured binding.)
    const WindInputMode mode = bad_sample.first;
    const S bad = bad_sample.second;
    SCOPED_TRACE(testing::Message() << "mode " << static_cast<int>(mode) << ", sample " << bad);
    Simulator<S, InputWind<S>> twin, sim;
    ASSERT_EQ(twin.init(ref.params, ref.table, ref.initial, S(0.01), InputWind<S>(mode)),
              Status::ok);
    ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), InputWind<S>(mode)),
              Status::ok);
    Vector3<S> good = Vector3<S>::Zero();
    expect_the_failure_changes_nothing<S>(
        twin, sim, [&](auto& s, int k) { s.wind().set_sample(sample(k)); },
        [&](auto& s) {
          good = s.wind().pending_sample();
          s.wind().set_sample(Vector3<S>(bad, bad, 0));
        },
        [&](auto& s) { s.wind().set_sample(good); });
  }
}

// The sensor adapter (both samplings, a Dryden fallback) on a logged
// sensor: its counters, its last good sample and its fallback's process are
// what they were; the sensor is read again when the step is tried again.
TYPED_TEST(FailedStepTest, TheSensorAdapterKeepsItsHealthAndItsFallback) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  std::vector<chutedyn_wind_sample> log;
  for (std::uint64_t i = 0; i < 60; ++i) {
    chutedyn_wind_sample s{};
    s.timestamp_us = i * 100000u;  // 10 Hz
    s.velocity_earth_m_s[0] = 0.1f * static_cast<float>(i % 7);
    s.velocity_earth_m_s[1] = 2.0f;
    s.valid = (i % 11 == 5) ? 0u : 1u;  // some invalid samples: counted
    log.push_back(s);
  }
  for (const port::SampleHold hold :
       {port::SampleHold::linear_interpolation, port::SampleHold::zero_order_hold}) {
    SCOPED_TRACE(testing::Message() << "sampling " << static_cast<int>(hold));
    using Adapter = port::SensorWind<S, DrydenTurbulence<S>>;
    using Source = Glitching<Named<Adapter, S>>;
    port::WindLogReplay twin_log(log.data(), log.size()), sim_log(log.data(), log.size());
    port::SensorWindConfig<S> config;
    config.mode = hold;
    Simulator<S, Source> twin, sim;
    ASSERT_EQ(
        twin.init(
            ref.params, ref.table, ref.initial, S(0.01),
            Source{Named<Adapter, S>(Adapter(twin_log.hook(), config, severe_turbulence<S>(9)))}),
        Status::ok);
    ASSERT_EQ(
        sim.init(
            ref.params, ref.table, ref.initial, S(0.01),
            Source{Named<Adapter, S>(Adapter(sim_log.hook(), config, severe_turbulence<S>(9)))}),
        Status::ok);
    const port::SensorWindHealth before = sim.wind().health();
    expect_the_failure_changes_nothing<S>(
        twin, sim, [](auto&, int) {}, [](auto& s) { s.wind().glitch = true; },
        [](auto& s) { s.wind().glitch = false; }, 155, 300);
    EXPECT_EQ(sim.wind().health().samples_accepted, twin.wind().health().samples_accepted);
    EXPECT_EQ(sim.wind().health().invalid, twin.wind().health().invalid);
    EXPECT_GT(sim.wind().health().invalid, before.invalid);
  }
}

}  // namespace
}  // namespace chutedyn::test
