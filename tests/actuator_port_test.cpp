// The actuator port from C++: Simulator::step(source)'s contract (only the
// port's bits pass, a non-finite command refuses the step and changes
// nothing, a failed step undoes the source's, a simulator without channels
// takes a source too), the C adapter through CommandSourceC, and the port
// flags' C and C++ names agreeing. The adapter's checks and faults are
// tested from C (tests/c/actuator_port_c_test.c, host and targets).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>

#include "chutedyn/port/actuator_port.h"
#include "chutedyn/port/flags.hpp"
#include "chutedyn/sim/command_source.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

static_assert(port::actuator_flag::no_command == CHUTEDYN_ACTUATOR_FLAG_NO_COMMAND &&
                  port::actuator_flag::not_finite == CHUTEDYN_ACTUATOR_FLAG_NOT_FINITE &&
                  port::actuator_flag::out_of_range == CHUTEDYN_ACTUATOR_FLAG_OUT_OF_RANGE &&
                  port::actuator_flag::rate_limited == CHUTEDYN_ACTUATOR_FLAG_RATE_LIMITED &&
                  port::actuator_flag::stale == CHUTEDYN_ACTUATOR_FLAG_STALE &&
                  port::actuator_flag::fallback == CHUTEDYN_ACTUATOR_FLAG_FALLBACK &&
                  port::actuator_flag::fault_injected == CHUTEDYN_ACTUATOR_FLAG_FAULT_INJECTED,
              "the actuator port's flags have one value in C and C++");

template <typename Scalar>
class ActuatorPortTest : public ::testing::Test {};
TYPED_TEST_SUITE(ActuatorPortTest, Scalars, );

template <typename S, int N>
using Steered = Simulator<S, StillAir<S>, AttitudeForm::euler, Abm4, Steerable<PaperModel, N>>;

// A source that gives fixed commands and flags and records its calls.
template <typename S>
struct ScriptedSource {
  S command[2] = {S(0.5), S(-0.25)};
  std::uint32_t flags = 0;
  int begun = 0, kept = 0, undone = 0, last_count = -1;
  std::uint32_t begin_step(S /*t_s*/, S /*step_s*/, int count, S* commands) {
    ++begun;
    last_count = count;
    for (int i = 0; i < count && i < 2; ++i)
      commands[i] = command[i];
    return flags;
  }
  void end_step(bool k) { ++(k ? kept : undone); }
};

template <typename S>
ControlSetup<S, 2> two_channels() {
  ControlSetup<S, 2> setup;
  setup.count = 2;
  setup.channel[0].time_constant_s = S(0.5);
  setup.channel[0].cy = S(0.12);
  setup.channel[1].cn_apex = S(0.004);
  return setup;
}

TYPED_TEST(ActuatorPortTest, SourceCommandsHoldFromTheStepAndOnlyPortBitsPass) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  Steered<S, 2> sim, by_hand;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), two_channels<S>()), Status::ok);
  ASSERT_EQ(by_hand.init(ref.params, ref.table, ref.initial, S(0.01), two_channels<S>()),
            Status::ok);
  ScriptedSource<S> src;
  src.flags = 0x80000000u | 0x00000101u;  // a port bit, and core bits that must not pass
  for (int k = 0; k < 50; ++k) {
    const StepResult<S> r = sim.step(src);
    ASSERT_EQ(r.status, Status::ok);
    EXPECT_EQ(r.flags & 0xFFFF0000u, 0x80000000u);
    EXPECT_EQ(r.flags & 0x1u, 0u);  // not the source's error bit
    EXPECT_EQ(sim.last_result().flags, r.flags);
    ASSERT_EQ(by_hand.command(0, src.command[0]), Status::ok);
    ASSERT_EQ(by_hand.command(1, src.command[1]), Status::ok);
    ASSERT_EQ(by_hand.step().status, Status::ok);
  }
  EXPECT_EQ(src.begun, 50);
  EXPECT_EQ(src.kept, 50);
  EXPECT_EQ(src.last_count, 2);
  EXPECT_EQ(sim.control_command(1), S(-0.25));
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(sim.state()(i), by_hand.state()(i)) << i;
  // Out of range: clamped and flagged by the core, as command() does.
  src.command[0] = S(1.5);
  const StepResult<S> r = sim.step(src);
  EXPECT_EQ(r.status, Status::ok);
  EXPECT_NE(r.flags & step_flag::control_command_clamped, 0u);
  EXPECT_EQ(sim.control_command(0), S(1));
}

TYPED_TEST(ActuatorPortTest, NonFiniteOrFailedStepChangesNothingAndUndoesTheSource) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  Steered<S, 2> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), two_channels<S>()), Status::ok);
  ASSERT_EQ(sim.command(0, S(0.75)), Status::ok);
  const auto y = sim.state();
  ScriptedSource<S> src;
  src.command[1] = std::numeric_limits<S>::quiet_NaN();
  StepResult<S> r = sim.step(src);
  EXPECT_EQ(r.status, Status::control_command_not_finite);
  EXPECT_EQ(src.undone, 1);
  EXPECT_EQ(sim.step_count(), 0u);
  EXPECT_EQ(sim.state(), y);
  EXPECT_EQ(sim.last_result().status, Status::control_command_not_finite);
  // The pending command given before is pending still: a plain step uses it.
  ASSERT_EQ(sim.step().status, Status::ok);
  EXPECT_EQ(sim.control_command(0), S(0.75));
  EXPECT_EQ(sim.control_command(1), S(0));
  // A step that fails in the model (a NaN wind sample): the source's step
  // is undone too, and the pending commands are those before it.
  Simulator<S, InputWind<S>, AttitudeForm::euler, Abm4, Steerable<PaperModel, 2>> fed;
  ASSERT_EQ(fed.init(ref.params, ref.table, ref.initial, S(0.01), two_channels<S>()), Status::ok);
  ASSERT_EQ(fed.command(1, S(0.125)), Status::ok);
  fed.wind().set_sample(Vector3<S>(std::numeric_limits<S>::quiet_NaN(), S(0), S(0)));
  const auto before = fed.state();
  ScriptedSource<S> fine;
  r = fed.step(fine);
  EXPECT_EQ(r.status, Status::wind_not_finite);
  EXPECT_EQ(fine.begun, 1);
  EXPECT_EQ(fine.undone, 1);
  EXPECT_EQ(fine.kept, 0);
  EXPECT_EQ(fed.state(), before);
  EXPECT_EQ(fed.step_count(), 0u);
  fed.wind().set_sample(Vector3<S>::Zero());
  ASSERT_EQ(fed.step().status, Status::ok);
  EXPECT_EQ(fed.control_command(0), S(0));
  EXPECT_EQ(fed.control_command(1), S(0.125));
}

// A simulator not initialised: a step with a source calls nothing of it
// and says not_initialised; the actuators and snapshots refuse; an
// initialised one refuses a snapshot into no buffer.
TYPED_TEST(ActuatorPortTest, AnUninitialisedSimulatorCallsNoSource) {
  using S = TypeParam;
  Steered<S, 2> sim;
  ScriptedSource<S> source;
  const StepResult<S> r = sim.step(source);
  EXPECT_EQ(r.status, Status::not_initialised);
  EXPECT_EQ(source.begun + source.kept + source.undone, 0);
  EXPECT_EQ(sim.set_actuator(0, S(0), S(0)), Status::not_initialised);
  unsigned char buffer[16];
  std::size_t written = 3;
  EXPECT_EQ(sim.snapshot(buffer, sizeof buffer, &written), Status::not_initialised);
  EXPECT_EQ(written, 0u);
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), two_channels<S>()), Status::ok);
  EXPECT_EQ(sim.snapshot(nullptr, 1u << 20, &written), Status::snapshot_buffer_too_small);
  EXPECT_EQ(sim.set_actuator(2, S(0), S(0)), Status::control_channel_invalid);
  EXPECT_EQ(sim.set_actuator(-1, S(0), S(0)), Status::control_channel_invalid);
}

TYPED_TEST(ActuatorPortTest, SimulatorWithoutChannelsTakesASource) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  Simulator<S> plain, reference;
  ASSERT_EQ(plain.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  ASSERT_EQ(reference.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  ScriptedSource<S> src;
  src.flags = 1u << 25;
  for (int k = 0; k < 20; ++k) {
    const StepResult<S> r = plain.step(src);
    ASSERT_EQ(r.status, Status::ok);
    EXPECT_EQ(r.flags & 0xFFFF0000u, 1u << 25);
    ASSERT_EQ(reference.step().status, Status::ok);
  }
  EXPECT_EQ(src.last_count, 0);
  EXPECT_EQ(plain.state(), reference.state());
}

// Flight software's hook, for the C adapter used from C++.
struct Issued {
  chutedyn_actuator_commands latest{};
  bool any = false;
};
chutedyn_actuator_read_result read_issued(void* context, std::uint64_t /*now_us*/,
                                          chutedyn_actuator_commands* out) {
  const auto* s = static_cast<const Issued*>(context);
  if (!s->any) return CHUTEDYN_ACTUATOR_READ_NO_DATA;
  *out = s->latest;
  return CHUTEDYN_ACTUATOR_READ_OK;
}

TYPED_TEST(ActuatorPortTest, AdapterThroughCommandSourceFallsBackToNeutral) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  Steered<S, 2> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), two_channels<S>()), Status::ok);
  Issued fs;
  const chutedyn_actuator_hook hook{&fs, read_issued, nullptr};
  chutedyn_actuator_config config = chutedyn_actuator_config_defaults(2u, 0.01f);
  config.fallback = CHUTEDYN_ACTUATOR_FALLBACK_NEUTRAL;
  config.stale_timeout_s = 0.05f;  // 5 steps
  chutedyn_actuator_adapter adapter;
  ASSERT_EQ(chutedyn_actuator_adapter_init(&adapter, &hook, &config), CHUTEDYN_STATUS_OK);
  const chutedyn_command_source c_source = chutedyn_actuator_adapter_source(&adapter);
  CommandSourceC<S> source(c_source);
  fs.latest.timestamp_us = 0;
  fs.latest.command[0] = 1.0f;
  fs.latest.command[1] = -1.0f;
  fs.any = true;
  std::uint32_t flags = 0;
  int first_fallback = -1;
  for (int k = 0; k < 10; ++k) {
    const StepResult<S> r = sim.step(source);
    ASSERT_EQ(r.status, Status::ok);
    flags = r.flags;
    if (port::actuator_degraded(flags) && first_fallback < 0) first_fallback = k;
  }
  EXPECT_EQ(first_fallback, 6);  // 0.06 s after the command at t = 0
  EXPECT_NE(flags & port::actuator_flag::fallback, 0u);
  EXPECT_TRUE(port::actuator_fault(flags));  // stale
  EXPECT_STREQ(port::actuator_flag::name(port::actuator_flag::stale), "actuator_stale");
  EXPECT_EQ(sim.control_command(0), S(0));
  EXPECT_EQ(sim.control_command(1), S(0));
  EXPECT_EQ(adapter.track.health.fallback, 4u);
  EXPECT_EQ(simulation_time_us(S(0.01) * S(3)), 30000u);
  EXPECT_EQ(simulation_time_us(S(-1)), 0u);
}

// Every port bit has its own name, prefixed by its adapter; any other bit,
// and a combination of bits, is "unknown".
TEST(PortFlags, EveryBitHasItsOwnNameAndOthersAreUnknown) {
  std::set<std::string> names;
  for (int b = 0; b < 32; ++b) {
    const std::uint32_t bit = 1u << b;
    const std::string sensor = port::sensor_flag::name(bit);
    const std::string actuator = port::actuator_flag::name(bit);
    if ((bit & port::sensor_flag::mask) != 0u) {
      EXPECT_EQ(sensor.rfind("sensor_", 0), 0u) << sensor;
      EXPECT_TRUE(names.insert(sensor).second) << sensor;
    } else {
      EXPECT_EQ(sensor, "unknown") << b;
    }
    if ((bit & port::actuator_flag::mask) != 0u) {
      EXPECT_EQ(actuator.rfind("actuator_", 0), 0u) << actuator;
      EXPECT_TRUE(names.insert(actuator).second) << actuator;
    } else {
      EXPECT_EQ(actuator, "unknown") << b;
    }
  }
  EXPECT_EQ(names.size(), 16u);  // nine sensor bits, seven actuator bits
  EXPECT_STREQ(port::sensor_flag::name(port::sensor_flag::mask), "unknown");
  EXPECT_STREQ(port::actuator_flag::name(port::actuator_flag::mask), "unknown");
}

}  // namespace
}  // namespace chutedyn::test
