// Control channels (MODEL.md section 8): the actuators' closed-form lag,
// the increments' loads against the section's formulas, an analytic limit
// of the whole model with a control, commands at step boundaries, the
// checks of every input, failed steps and snapshots.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename Scalar>
class ControlTest : public ::testing::Test {};
TYPED_TEST_SUITE(ControlTest, Scalars, );

constexpr int kChannels = 4;
template <typename S, class Wind = StillAir<S>>
using ChannelSim = Simulator<S, Wind, AttitudeForm::euler, Abm4, Steerable<PaperModel, kChannels>>;

template <typename S>
ControlChannel<S> channel(S tau, S cx, S cy, S cz, S cl, S cm, S cn) {
  ControlChannel<S> c;
  c.time_constant_s = tau;
  c.cx = cx;
  c.cy = cy;
  c.cz = cz;
  c.cl_apex = cl;
  c.cm_apex = cm;
  c.cn_apex = cn;
  return c;
}

// Two slip channels and a turn, coefficients of a plausible size.
template <typename S>
ControlSetup<S, kChannels> slip_and_turn(S tau) {
  ControlSetup<S, kChannels> setup;
  setup.count = 3;
  setup.channel[0] = channel<S>(tau, S(0.12), S(0), S(-0.02), S(0), S(0.03), S(0));
  setup.channel[1] = channel<S>(tau, S(0), S(0.12), S(-0.02), S(-0.03), S(0), S(0));
  setup.channel[2] = channel<S>(tau, S(0), S(0), S(0), S(0), S(0), S(0.01));
  return setup;
}

TYPED_TEST(ControlTest, ActuatorFollowsTheClosedFormLag) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  ControlSetup<S, kChannels> setup = slip_and_turn<S>(S(0.5));
  setup.channel[0].initial_position = S(-0.5);
  Actuators<S, kChannels> act;
  ASSERT_EQ(act.init(setup, ref.params.canopy.nominal_diameter_m,
                     ref.params.canopy.apex_to_centroid_m, S(0.01)),
            Status::ok);
  ActuatorState<S, kChannels> s = act.initial_state();
  EXPECT_EQ(s.position(0), S(-0.5));
  const S commands[kChannels] = {S(1), S(0), S(0), S(0)};
  EXPECT_FALSE(act.apply_commands(s, commands));  // a lag: the position is continuous
  double worst = 0, worst_mid = 0;
  for (int n = 1; n <= 300; ++n) {
    // Inside the step, at its middle: a(t) = c + (a_k - c) e^(-(t - t_k)/tau).
    const double mid = 1 + (-0.5 - 1) * std::exp(-((n - 1) * 0.01 + 0.005) / 0.5);
    worst_mid = std::max(worst_mid, std::abs(d(act.position_after(s, 0, S(0.005))) - mid));
    act.advance_one_step(s);
    const double exact = 1 + (-0.5 - 1) * std::exp(-n * 0.01 / 0.5);
    worst = std::max(worst, std::abs(d(s.position(0)) - exact));
  }
  // The position is advanced by one factor e^(-h/tau) a step: the rounding
  // of 300 products (float 6e-8 each, relative).
  EXPECT_LT(worst, is_float<S> ? 2e-6 : 1e-14);
  EXPECT_LT(worst_mid, is_float<S> ? 2e-6 : 1e-14);
  // Without lag the position is the command, and a new command jumps.
  ControlSetup<S, kChannels> direct = slip_and_turn<S>(S(0));
  direct.channel[1].initial_command = S(0.25);
  ASSERT_EQ(act.init(direct, ref.params.canopy.nominal_diameter_m,
                     ref.params.canopy.apex_to_centroid_m, S(0.01)),
            Status::ok);
  s = act.initial_state();
  EXPECT_EQ(s.position(1), S(0.25));
  const S jump[kChannels] = {S(0), S(-1), S(0), S(0)};
  EXPECT_TRUE(act.apply_commands(s, jump));
  EXPECT_EQ(act.position_after(s, 1, S(0.007)), S(-1));
}

TYPED_TEST(ControlTest, IncrementsAreTheLoadsOfSection8) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  const ControlSetup<S, kChannels> setup = slip_and_turn<S>(S(0));
  Actuators<S, kChannels> act;
  ASSERT_EQ(act.init(setup, ref.params.canopy.nominal_diameter_m,
                     ref.params.canopy.apex_to_centroid_m, S(0.01)),
            Status::ok);
  ActuatorState<S, kChannels> s = act.initial_state();
  const S a[kChannels] = {S(0.7), S(-0.4), S(1), S(0)};
  (void)act.apply_commands(s, a);
  Model<S> model;
  ASSERT_EQ(model.init(ref.params, ref.table), Status::ok);
  // A state with incidence, lateral flow in x and y and rotation.
  StateVector<S> y = ref.initial.to_vector();
  y(state::u) = S(6);
  y(state::v) = S(-3);
  y(state::w) = S(24);
  y(state::q) = S(0.2);
  StateVector<S> f_plain, f_steered;
  Diagnostics<S> plain, steered;
  const StillAir<S> air;
  ASSERT_EQ(model.derivatives(S(0), y, air, f_plain, plain), 0u);
  const ControlView<S, kChannels> view{&act, &s, S(0)};
  ASSERT_EQ(model.derivatives(S(0), y, air, f_steered, steered, true, view), 0u);
  // MODEL.md section 8, evaluated here in double from the inputs.
  const auto& c = ref.spec.params;
  const double d0 = c.canopy.nominal_diameter_m, dc = c.canopy.apex_to_centroid_m;
  const Vector3<double> v = plain.air_velocity_c_body_m_s.template cast<double>();
  const double qs =
      0.5 * c.environment.air_density_kg_m3 * v.squaredNorm() * kPi<double> * d0 * d0 / 4;
  Vector3<double> force = Vector3<double>::Zero(), moment = Vector3<double>::Zero();
  for (int i = 0; i < setup.count; ++i) {
    const auto& k = setup.channel[i];
    const double ai = d(a[i]);
    force += qs * ai * Vector3<double>(d(k.cx), d(k.cy), d(k.cz));
    moment += qs * d0 * ai *
              Vector3<double>(d(k.cl_apex) + dc / d0 * d(k.cy), d(k.cm_apex) - dc / d0 * d(k.cx),
                              d(k.cn_apex));
  }
  const Vector3<double> df = (steered.force_body_n - plain.force_body_n).template cast<double>();
  const Vector3<double> dm =
      (steered.moment_body_n_m - plain.moment_body_n_m).template cast<double>();
  // Relative to the canopy's own loads (hundreds of N, kN m): rounding.
  const double tol = is_float<S> ? 2e-3 : 1e-9;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(df(i), force(i), tol * d(plain.force_body_n.norm())) << i;
    EXPECT_NEAR(dm(i), moment(i), tol * d(plain.force_body_n.norm()) * d0) << i;
  }
  EXPECT_GT(force.norm(), 10.0);  // the increments are not negligible
  // The state's derivatives differ through the loads only: the kinematics
  // (rows x1..psi) are the same.
  for (int i = state::theta; i <= state::z1; ++i)
    EXPECT_EQ(f_steered(i), f_plain(i)) << i;
}

TYPED_TEST(ControlTest, ZeroPositionsLeaveThePaperModelBitForBit) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  Simulator<S> paper;
  ChannelSim<S> steered;
  ASSERT_EQ(paper.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  ASSERT_EQ(steered.init(ref.params, ref.table, ref.initial, S(0.01), slip_and_turn<S>(S(0.3))),
            Status::ok);
  for (int n = 0; n < 2000; ++n) {
    ASSERT_TRUE(paper.step().ok());
    ASSERT_TRUE(steered.step().ok());
  }
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(steered.state()(i), paper.state()(i)) << i;
}

// An axial drag increment at full position: the terminal velocity of the
// axial descent in closed form, m g = rho/2 W^2 ((CT(0) - cz) S0 + CDp Sp).
TYPED_TEST(ControlTest, AxialDragIncrementGivesTheClosedFormTerminalVelocity) {
  using S = TypeParam;
  auto ref = load_reference<S>("aeroconical-still-air.json");
  ref.initial.theta_rad = 0;
  ControlSetup<S, kChannels> setup;
  setup.count = 1;
  setup.channel[0] = channel<S>(S(0.4), S(0), S(0), S(-0.25), S(0), S(0), S(0));
  ChannelSim<S> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), setup), Status::ok);
  ASSERT_EQ(sim.command(0, S(1)), Status::ok);
  for (int n = 0; n < 6000; ++n)
    ASSERT_TRUE(sim.step().ok());
  const auto& c = ref.spec;
  const double s0 =
      kPi<double> * c.params.canopy.nominal_diameter_m * c.params.canopy.nominal_diameter_m / 4;
  const double ct0 = c.table[0].cd + 0.25;
  const double m = c.params.canopy.mass_kg + c.params.payload.mass_kg;
  const double w_terminal = std::sqrt(
      2 * m * c.params.environment.gravity_m_s2 /
      (c.params.environment.air_density_kg_m3 *
       (ct0 * s0 + c.params.payload.drag_coefficient * c.params.payload.reference_area_m2)));
  // 60 s = 150 time constants: the command (e^-150 is below the
  // resolution of 1 in either scalar).
  EXPECT_EQ(d(sim.control_position(0)), 1.0);
  // Converged: what remains is rounding (as the table-only descent).
  EXPECT_NEAR(d(sim.state()(state::w)), w_terminal, (is_float<S> ? 2e-6 : 1e-12) * w_terminal);
  EXPECT_EQ(d(sim.state()(state::u)), 0.0);
  EXPECT_EQ(d(sim.state()(state::theta)), 0.0);
}

// A lateral force increment trims the canopy into a slip along its x axis:
// from an axial descent it drifts towards +x in still air.
TYPED_TEST(ControlTest, ASlipChannelMovesTheCanopyAlongItsForce) {
  using S = TypeParam;
  auto ref = load_reference<S>("aeroconical-still-air.json");
  ref.initial.theta_rad = 0;
  ChannelSim<S> sim, neutral;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), slip_and_turn<S>(S(0.5))),
            Status::ok);
  ASSERT_EQ(neutral.init(ref.params, ref.table, ref.initial, S(0.01), slip_and_turn<S>(S(0.5))),
            Status::ok);
  ASSERT_EQ(sim.command(0, S(1)), Status::ok);
  for (int n = 0; n < 3000; ++n) {
    ASSERT_TRUE(sim.step().ok());
    ASSERT_TRUE(neutral.step().ok());
  }
  EXPECT_GT(d(sim.state()(state::x1)), 5.0);
  EXPECT_EQ(d(neutral.state()(state::x1)), 0.0);
  EXPECT_NEAR(d(sim.state()(state::y1)), 0.0, 1e-9);  // the slip stays in the x-z plane
}

TYPED_TEST(ControlTest, ACommandHoldsFromTheNextStepsStart) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  for (const S tau : {S(0), S(0.2)}) {
    ChannelSim<S> sim, twin;
    ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), slip_and_turn<S>(tau)),
              Status::ok);
    ASSERT_EQ(twin.init(ref.params, ref.table, ref.initial, S(0.01), slip_and_turn<S>(tau)),
              Status::ok);
    for (int n = 0; n < 500; ++n) {
      ASSERT_TRUE(sim.step().ok());
      ASSERT_TRUE(twin.step().ok());
    }
    // Given now (t = 5 s): nothing so far changes; the command is pending.
    ASSERT_EQ(sim.command(1, S(-0.8)), Status::ok);
    EXPECT_EQ(sim.control_command(1), S(0));
    EXPECT_EQ(sim.control_position(1), S(0));
    const StepResult<S> r = sim.step();
    ASSERT_TRUE(r.ok());
    ASSERT_TRUE(twin.step().ok());
    EXPECT_EQ(sim.control_command(1), S(-0.8));
    if (tau == S(0)) {
      // A jump: the history restarts at the boundary.
      EXPECT_NE(r.flags & step_flag::history_restarted, 0u);
      EXPECT_EQ(sim.control_position(1), S(-0.8));
    } else {
      EXPECT_EQ(r.flags & step_flag::history_restarted, 0u);
      EXPECT_NEAR(d(sim.control_position(1)), -0.8 * (1 - std::exp(-0.01 / 0.2)), 1e-6);
    }
    EXPECT_NE(sim.state()(state::v), twin.state()(state::v));
    const StepResult<S> next = sim.step();
    EXPECT_EQ(next.flags & step_flag::history_restarted, 0u);
  }
}

TYPED_TEST(ControlTest, BadCommandsAreRefusedOrClampedAndFlagged) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  ChannelSim<S> sim;
  EXPECT_EQ(sim.command(0, S(0.5)), Status::not_initialised);
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), slip_and_turn<S>(S(0))),
            Status::ok);
  EXPECT_EQ(sim.control_count(), 3);
  EXPECT_EQ(sim.command(-1, S(0.5)), Status::control_channel_invalid);
  EXPECT_EQ(sim.command(3, S(0.5)), Status::control_channel_invalid);
  ASSERT_EQ(sim.command(0, S(0.5)), Status::ok);
  EXPECT_EQ(sim.command(0, std::numeric_limits<S>::quiet_NaN()),
            Status::control_command_not_finite);
  EXPECT_EQ(sim.command(0, std::numeric_limits<S>::infinity()), Status::control_command_not_finite);
  StepResult<S> r = sim.step();
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(sim.control_command(0), S(0.5));  // the last valid command
  EXPECT_EQ(r.flags & step_flag::control_command_clamped, 0u);
  ASSERT_EQ(sim.command(0, S(2.5)), Status::ok);
  ASSERT_EQ(sim.command(1, S(-1.0001)), Status::ok);
  r = sim.step();
  ASSERT_TRUE(r.ok());
  EXPECT_NE(r.flags & step_flag::control_command_clamped, 0u);
  EXPECT_EQ(sim.control_command(0), S(1));
  EXPECT_EQ(sim.control_command(1), S(-1));
  r = sim.step();
  EXPECT_EQ(r.flags & step_flag::control_command_clamped, 0u);  // reported once
  // A simulator without channels has none.
  Simulator<S> plain;
  ASSERT_EQ(plain.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  EXPECT_EQ(plain.control_count(), 0);
  EXPECT_EQ(plain.command(0, S(0)), Status::control_channel_invalid);
}

TYPED_TEST(ControlTest, EverySetupCheckNamesItsField) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const auto refused = [&](ControlSetup<S, kChannels> setup) {
    ChannelSim<S> sim;
    return sim.init(ref.params, ref.table, ref.initial, S(0.01), setup);
  };
  auto setup = slip_and_turn<S>(S(0.1));
  setup.count = 5;
  EXPECT_EQ(refused(setup), Status::control_channel_count_invalid);
  setup.count = -1;
  EXPECT_EQ(refused(setup), Status::control_channel_count_invalid);
  setup = slip_and_turn<S>(S(-0.1));
  EXPECT_EQ(refused(setup), Status::control_time_constant_invalid);
  setup = slip_and_turn<S>(nan);
  EXPECT_EQ(refused(setup), Status::control_time_constant_invalid);
  for (int k = 0; k < 6; ++k) {
    setup = slip_and_turn<S>(S(0.1));
    S* fields[6] = {&setup.channel[2].cx,      &setup.channel[2].cy,
                    &setup.channel[2].cz,      &setup.channel[2].cl_apex,
                    &setup.channel[2].cm_apex, &setup.channel[2].cn_apex};
    *fields[k] = std::numeric_limits<S>::infinity();
    EXPECT_EQ(refused(setup), Status::control_coefficient_not_finite) << k;
  }
  setup = slip_and_turn<S>(S(0.1));
  setup.channel[0].initial_position = S(1.5);
  EXPECT_EQ(refused(setup), Status::control_position_invalid);
  setup = slip_and_turn<S>(S(0.1));
  setup.channel[0].initial_command = nan;
  EXPECT_EQ(refused(setup), Status::control_position_invalid);
  // A channel past the count is not looked at.
  setup = slip_and_turn<S>(S(0.1));
  setup.channel[3].time_constant_s = nan;
  EXPECT_EQ(refused(setup), Status::ok);
  // A simulator without room for channels refuses any.
  Simulator<S> plain;
  typename Simulator<S>::ControlSetupType one;
  one.count = 1;
  EXPECT_EQ(plain.init(ref.params, ref.table, ref.initial, S(0.01), one),
            Status::control_channel_count_invalid);
}

TYPED_TEST(ControlTest, SetActuatorReplacesTheActuatorAsSetStateReplacesTheState) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  ControlSetup<S, kChannels> setup = slip_and_turn<S>(S(0.5));
  setup.channel[2].time_constant_s = S(0);
  ChannelSim<S> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), setup), Status::ok);
  for (int n = 0; n < 100; ++n)
    ASSERT_TRUE(sim.step().ok());
  EXPECT_EQ(sim.set_actuator(3, S(0), S(0)), Status::control_channel_invalid);
  EXPECT_EQ(sim.set_actuator(0, S(1.5), S(0)), Status::control_position_invalid);
  EXPECT_EQ(sim.set_actuator(0, S(0), std::numeric_limits<S>::quiet_NaN()),
            Status::control_position_invalid);
  EXPECT_EQ(sim.control_position(0), S(0));  // nothing changed
  ASSERT_EQ(sim.set_actuator(0, S(0.3), S(0.8)), Status::ok);
  // Kept as 0.8 + (0.3 - 0.8): 0.3 to the rounding of that sum.
  EXPECT_NEAR(d(sim.control_position(0)), 0.3, is_float<S> ? 6e-8 : 1e-16);
  EXPECT_EQ(sim.control_command(0), S(0.8));
  ASSERT_EQ(sim.set_actuator(2, S(0.3), S(-0.6)), Status::ok);  // no lag: at its command
  EXPECT_EQ(sim.control_position(2), S(-0.6));
  // The history restarts, as after set_state; the lag goes on from 0.3.
  const StepResult<S> r = sim.step();
  ASSERT_TRUE(r.ok());
  EXPECT_NE(r.flags & step_flag::startup, 0u);
  EXPECT_NEAR(d(sim.control_position(0)), 0.8 + (0.3 - 0.8) * std::exp(-0.01 / 0.5), 1e-6);
  EXPECT_EQ(sim.control_command(2), S(-0.6));  // the pending command is the new one
}

// A source whose evaluations turn to NaN while *glitch is set.
template <typename S>
struct GlitchWind {
  const bool* glitch = nullptr;
  Vector3<S> operator()(S /*t_s*/, const Vector3<S>& /*x*/) const {
    return *glitch ? Vector3<S>::Constant(std::numeric_limits<S>::quiet_NaN()) : Vector3<S>::Zero();
  }
};

TYPED_TEST(ControlTest, AFailedStepKeepsTheActuatorsAndThePendingCommand) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  bool glitch = false;
  ChannelSim<S, GlitchWind<S>> sim, twin;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), slip_and_turn<S>(S(0.3)),
                     GlitchWind<S>{&glitch}),
            Status::ok);
  ASSERT_EQ(twin.init(ref.params, ref.table, ref.initial, S(0.01), slip_and_turn<S>(S(0.3)),
                      GlitchWind<S>{&glitch}),
            Status::ok);
  for (ChannelSim<S, GlitchWind<S>>* s : {&sim, &twin}) {
    ASSERT_EQ(s->command(0, S(0.6)), Status::ok);
    for (int n = 0; n < 50; ++n)
      ASSERT_TRUE(s->step().ok());
    ASSERT_EQ(s->command(0, S(-3)), Status::ok);  // clamped, pending
  }
  const std::vector<unsigned char> before = [&] {
    std::vector<unsigned char> b(sim.snapshot_size());
    EXPECT_EQ(sim.snapshot(b.data(), b.size()), Status::ok);
    return b;
  }();
  glitch = true;
  const StepResult<S> failed = sim.step();
  EXPECT_EQ(failed.status, Status::wind_not_finite);
  glitch = false;
  std::vector<unsigned char> after(sim.snapshot_size());
  ASSERT_EQ(sim.snapshot(after.data(), after.size()), Status::ok);
  // (The snapshot holds the last result's status: that alone differs.)
  EXPECT_EQ(sim.control_position(0), twin.control_position(0));
  EXPECT_EQ(sim.control_command(0), S(0.6));
  // Tried again, the step takes the pending command, as the twin's does.
  const StepResult<S> r = sim.step(), t = twin.step();
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.flags, t.flags);
  EXPECT_NE(r.flags & step_flag::control_command_clamped, 0u);
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(sim.state()(i), twin.state()(i)) << i;
  EXPECT_EQ(sim.control_position(0), twin.control_position(0));
  EXPECT_EQ(sim.control_command(0), S(-1));
  EXPECT_EQ(before.size(), after.size());
}

TYPED_TEST(ControlTest, SnapshotsCarryTheActuatorsAndTheirConfiguration) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  ChannelSim<S> sim, copy;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, S(0.01), slip_and_turn<S>(S(0.4))),
            Status::ok);
  ASSERT_EQ(copy.init(ref.params, ref.table, ref.initial, S(0.01), slip_and_turn<S>(S(0.4))),
            Status::ok);
  ASSERT_EQ(sim.command(1, S(0.9)), Status::ok);
  for (int n = 0; n < 120; ++n)
    ASSERT_TRUE(sim.step().ok());
  ASSERT_EQ(sim.command(2, S(-0.5)), Status::ok);  // pending at the snapshot
  std::vector<unsigned char> bytes(sim.snapshot_size());
  ASSERT_EQ(sim.snapshot(bytes.data(), bytes.size()), Status::ok);
  ASSERT_EQ(copy.restore(bytes.data(), bytes.size()), Status::ok);
  EXPECT_EQ(copy.control_position(1), sim.control_position(1));
  for (int n = 0; n < 300; ++n) {
    ASSERT_TRUE(sim.step().ok());
    ASSERT_TRUE(copy.step().ok());
  }
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(copy.state()(i), sim.state()(i)) << i;
  EXPECT_EQ(copy.control_command(2), S(-0.5));
  // Every field of the setup is in the fingerprint.
  for (int k = 0; k < 9; ++k) {
    ControlSetup<S, kChannels> other = slip_and_turn<S>(S(0.4));
    ControlChannel<S>& c = other.channel[1];
    S* fields[9] = {&c.time_constant_s, &c.cx,      &c.cy,      &c.cz,
                    &c.cl_apex,         &c.cm_apex, &c.cn_apex, &c.initial_command,
                    &c.initial_position};
    *fields[k] += S(0.125);
    ChannelSim<S> different;
    ASSERT_EQ(different.init(ref.params, ref.table, ref.initial, S(0.01), other), Status::ok);
    EXPECT_EQ(different.restore(bytes.data(), bytes.size()), Status::snapshot_config_mismatch) << k;
  }
  ControlSetup<S, kChannels> fewer = slip_and_turn<S>(S(0.4));
  fewer.count = 2;
  ChannelSim<S> different;
  ASSERT_EQ(different.init(ref.params, ref.table, ref.initial, S(0.01), fewer), Status::ok);
  EXPECT_EQ(different.restore(bytes.data(), bytes.size()), Status::snapshot_config_mismatch);
}

// The control loads join the canopy's in either canopy policy and either
// attitude form: a slip moves the quaternion form as the Euler form.
TYPED_TEST(ControlTest, TheQuaternionFormFliesTheSameControlledDrop) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("flat-circular-still-air.json");
  ChannelSim<S> euler;
  Simulator<S, StillAir<S>, AttitudeForm::quaternion, Abm4, Steerable<PaperModel, kChannels>> quat;
  ASSERT_EQ(euler.init(ref.params, ref.table, ref.initial, S(0.01), slip_and_turn<S>(S(0.5))),
            Status::ok);
  ASSERT_EQ(quat.init(ref.params, ref.table, ref.initial, S(0.01), slip_and_turn<S>(S(0.5))),
            Status::ok);
  ASSERT_EQ(euler.command(1, S(1)), Status::ok);
  ASSERT_EQ(quat.command(1, S(1)), Status::ok);
  for (int n = 0; n < 2000; ++n) {
    ASSERT_TRUE(euler.step().ok());
    ASSERT_TRUE(quat.step().ok());
  }
  // Two integrations of the same equations: they agree to their
  // truncation and rounding error (the reference cases' 1e-3 m scale).
  EXPECT_GT(std::abs(d(euler.state()(state::y1))), 1.0);
  EXPECT_NEAR(d(quat.state()(state::y1)), d(euler.state()(state::y1)), is_float<S> ? 2e-2 : 1e-3);
  EXPECT_NEAR(d(quat.state()(state::x1)), d(euler.state()(state::x1)), is_float<S> ? 2e-2 : 1e-3);
}

}  // namespace
}  // namespace chutedyn::test
