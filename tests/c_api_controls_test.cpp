// Control channels through the C API: commands in, positions out, the same
// flight as the C++ simulator's, and every bad argument named.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "c_api_support.hpp"
#include "chutedyn/c_api.h"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

using CReal = chutedyn_real;

chutedyn_controls two_slips() {
  chutedyn_controls c{};
  c.count = 2;
  c.channel[0].time_constant_s = CReal(0.5);
  c.channel[0].cx = CReal(0.12);
  c.channel[1].time_constant_s = CReal(0);
  c.channel[1].cy = CReal(0.12);
  c.channel[1].cm_apex = CReal(0.01);
  c.channel[1].initial_command = CReal(0.25);
  return c;
}

TEST(CApiControlTest, CommandsInPositionsOutAsTheCppSimulatorFlies) {
  const Inputs& in = reference_inputs();
  const chutedyn_controls controls = two_slips();
  chutedyn_sim sim;
  ASSERT_EQ(
      chutedyn_init_controlled(&sim, &in.params, &in.table, nullptr, in.y, &in.config, &controls),
      CHUTEDYN_STATUS_OK);
  // The same drop in C++: the C API's simulator is this one.
  const auto& ref = lasting_reference<CReal>("flat-circular-still-air.json");
  Simulator<CReal, InputWind<CReal>, AttitudeForm::euler, Abm4, Steerable<SelectableModel, 4>> cpp;
  typename decltype(cpp)::ControlSetupType setup;
  setup.count = 2;
  for (int i = 0; i < 2; ++i) {
    const chutedyn_control_channel& c = controls.channel[i];
    setup.channel[i] = ControlChannel<CReal>{
        c.time_constant_s, c.cx, c.cy, c.cz, c.cl_apex, c.cm_apex, c.cn_apex, c.initial_command,
        c.initial_position};
  }
  ASSERT_EQ(cpp.init(ref.params, ref.table, ref.initial, CReal(0.01), setup,
                     InputWind<CReal>(WindInputMode::ramp)),
            Status::ok);
  chutedyn_real positions[CHUTEDYN_MAX_CONTROL_CHANNELS], commands[CHUTEDYN_MAX_CONTROL_CHANNELS];
  uint32_t count = 0;
  ASSERT_EQ(chutedyn_get_controls(&sim, positions, commands, &count), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(count, 2u);
  EXPECT_EQ(positions[1], CReal(0.25));  // no lag: at its initial command
  EXPECT_EQ(positions[2], CReal(0));     // past the count
  const chutedyn_real calm[3] = {0, 0, 0};
  for (int n = 0; n < 400; ++n) {
    if (n == 100) {
      ASSERT_EQ(chutedyn_command(&sim, 0, CReal(1)), CHUTEDYN_STATUS_OK);
      ASSERT_EQ(cpp.command(0, CReal(1)), Status::ok);
    }
    if (n == 200) {
      ASSERT_EQ(chutedyn_command(&sim, 1, CReal(-1)), CHUTEDYN_STATUS_OK);
      ASSERT_EQ(cpp.command(1, CReal(-1)), Status::ok);
    }
    chutedyn_step_result r{};
    ASSERT_EQ(chutedyn_step(&sim, calm, &r), CHUTEDYN_STATUS_OK);
    const StepResult<CReal> rc = cpp.step();
    ASSERT_EQ(r.flags, rc.flags) << n;
  }
  chutedyn_real y[CHUTEDYN_STATE_SIZE];
  ASSERT_EQ(chutedyn_get_state(&sim, y), CHUTEDYN_STATUS_OK);
  for (int i = 0; i < CHUTEDYN_STATE_SIZE; ++i)
    EXPECT_EQ(y[i], cpp.state()(i)) << i;
  ASSERT_EQ(chutedyn_get_controls(&sim, positions, commands, nullptr), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(positions[0], cpp.control_position(0));
  EXPECT_NEAR(static_cast<double>(positions[0]), 1 - std::exp(-3.0 / 0.5), 1e-6);
  EXPECT_EQ(positions[1], CReal(-1));
  EXPECT_EQ(commands[1], CReal(-1));
  // A snapshot carries the actuators.
  std::size_t size = 0;
  ASSERT_EQ(chutedyn_snapshot_size(&sim, &size), CHUTEDYN_STATUS_OK);
  std::vector<unsigned char> bytes(size);
  ASSERT_EQ(chutedyn_snapshot(&sim, bytes.data(), bytes.size(), nullptr), CHUTEDYN_STATUS_OK);
  EXPECT_LE(size, CHUTEDYN_SNAPSHOT_MAX_BYTES);
  chutedyn_sim other;
  ASSERT_EQ(
      chutedyn_init_controlled(&other, &in.params, &in.table, nullptr, in.y, &in.config, &controls),
      CHUTEDYN_STATUS_OK);
  ASSERT_EQ(chutedyn_restore(&other, bytes.data(), bytes.size()), CHUTEDYN_STATUS_OK);
  ASSERT_EQ(chutedyn_get_controls(&other, positions, nullptr, nullptr), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(positions[0], cpp.control_position(0));
  // Without controls the simulator is the plain C API's: no snapshot of
  // one restores into the other.
  chutedyn_sim plain;
  ASSERT_EQ(chutedyn_init(&plain, &in.params, &in.table, in.y, &in.config), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(chutedyn_restore(&plain, bytes.data(), bytes.size()),
            CHUTEDYN_STATUS_SNAPSHOT_CONFIG_MISMATCH);
  EXPECT_EQ(chutedyn_command(&plain, 0, CReal(0.5)), CHUTEDYN_STATUS_CONTROL_CHANNEL_INVALID);
  EXPECT_EQ(chutedyn_fini(&sim), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(chutedyn_fini(&other), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(chutedyn_fini(&plain), CHUTEDYN_STATUS_OK);
}

TEST(CApiControlTest, BadControlArgumentsAreNamed) {
  const Inputs& in = reference_inputs();
  chutedyn_sim sim;
  chutedyn_controls controls = two_slips();
  controls.count = CHUTEDYN_MAX_CONTROL_CHANNELS + 1;
  EXPECT_EQ(
      chutedyn_init_controlled(&sim, &in.params, &in.table, nullptr, in.y, &in.config, &controls),
      CHUTEDYN_STATUS_CONTROL_CHANNEL_COUNT_INVALID);
  controls = two_slips();
  controls.channel[0].time_constant_s = CReal(-1);
  EXPECT_EQ(
      chutedyn_init_controlled(&sim, &in.params, &in.table, nullptr, in.y, &in.config, &controls),
      CHUTEDYN_STATUS_CONTROL_TIME_CONSTANT_INVALID);
  controls = two_slips();
  controls.channel[1].cn_apex = std::numeric_limits<CReal>::quiet_NaN();
  EXPECT_EQ(
      chutedyn_init_controlled(&sim, &in.params, &in.table, nullptr, in.y, &in.config, &controls),
      CHUTEDYN_STATUS_CONTROL_COEFFICIENT_NOT_FINITE);
  controls = two_slips();
  controls.channel[1].initial_command = CReal(2);
  EXPECT_EQ(
      chutedyn_init_controlled(&sim, &in.params, &in.table, nullptr, in.y, &in.config, &controls),
      CHUTEDYN_STATUS_CONTROL_POSITION_INVALID);
  // Exactly one of table and grid.
  controls = two_slips();
  EXPECT_EQ(
      chutedyn_init_controlled(&sim, &in.params, nullptr, nullptr, in.y, &in.config, &controls),
      CHUTEDYN_STATUS_NULL_ARGUMENT);
  const chutedyn_aero_grid grid{};
  EXPECT_EQ(
      chutedyn_init_controlled(&sim, &in.params, &in.table, &grid, in.y, &in.config, &controls),
      CHUTEDYN_STATUS_NULL_ARGUMENT);
  // NULL controls: none.
  ASSERT_EQ(
      chutedyn_init_controlled(&sim, &in.params, &in.table, nullptr, in.y, &in.config, nullptr),
      CHUTEDYN_STATUS_OK);
  uint32_t count = 7;
  ASSERT_EQ(chutedyn_get_controls(&sim, nullptr, nullptr, &count), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(count, 0u);
  ASSERT_EQ(
      chutedyn_init_controlled(&sim, &in.params, &in.table, nullptr, in.y, &in.config, &controls),
      CHUTEDYN_STATUS_OK);
  EXPECT_EQ(chutedyn_command(nullptr, 0, CReal(0)), CHUTEDYN_STATUS_NULL_ARGUMENT);
  EXPECT_EQ(chutedyn_get_controls(nullptr, nullptr, nullptr, nullptr),
            CHUTEDYN_STATUS_NULL_ARGUMENT);
  EXPECT_EQ(chutedyn_command(&sim, 2, CReal(0)), CHUTEDYN_STATUS_CONTROL_CHANNEL_INVALID);
  EXPECT_EQ(chutedyn_command(&sim, 4000000000u, CReal(0)), CHUTEDYN_STATUS_CONTROL_CHANNEL_INVALID);
  EXPECT_EQ(chutedyn_command(&sim, 0, std::numeric_limits<CReal>::infinity()),
            CHUTEDYN_STATUS_CONTROL_COMMAND_NOT_FINITE);
  ASSERT_EQ(chutedyn_command(&sim, 0, CReal(7)), CHUTEDYN_STATUS_OK);  // clamped, flagged
  const chutedyn_real calm[3] = {0, 0, 0};
  chutedyn_step_result r{};
  ASSERT_EQ(chutedyn_step(&sim, calm, &r), CHUTEDYN_STATUS_OK);
  EXPECT_NE(r.flags & (1u << 15), 0u);
  chutedyn_real commands[CHUTEDYN_MAX_CONTROL_CHANNELS];
  ASSERT_EQ(chutedyn_get_controls(&sim, nullptr, commands, nullptr), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(commands[0], CReal(1));
  EXPECT_EQ(chutedyn_fini(&sim), CHUTEDYN_STATUS_OK);
}

}  // namespace
}  // namespace chutedyn::test
