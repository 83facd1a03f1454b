// The unsteady damping term (canopy.pitch_damping, C_mq; model/model.hpp,
// lib/docs/identification.md, model/pitch_damping.hpp): a model option; 0
// (and any model without it) is the paper's model bit for bit; on, exactly
// the moment q_c S0 D0 C_mq (D0 / 2 V_c) (p, q, 0) about C added to the
// canopy's, nothing else changed; a negative C_mq damps the swing, a
// positive one feeds it; not finite, or not 0 in a model without the term:
// refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "chutedyn/chutedyn.hpp"
#include "test_support.hpp"

namespace chutedyn {
namespace {

using test::load_reference;
// The paper's model with the term always computed.
using Damped = ModelOf<TableCanopy, PaperEquations, ConstantDensity, PitchDamping>;

// A canopy swinging and sideslipping: rates about all three axes.
StateVector<double> swinging_state() {
  StateVector<double> y = StateVector<double>::Zero();
  y(state::u) = 1.2;
  y(state::v) = -0.7;
  y(state::w) = 7.5;
  y(state::p) = 0.21;
  y(state::q) = -0.34;
  y(state::r) = 0.05;
  y(state::theta) = 0.2;
  y(state::phi) = -0.1;
  y(state::z1) = 100;
  return y;
}

TEST(PitchDamping, IsExactlyTheDampingMomentAboutTheCentroid) {
  const auto ref = load_reference<double>("aeroconical-still-air.json");
  Parameters<double> damped = ref.params;
  damped.canopy.pitch_damping = -0.6;
  Model<double> plain;
  Model<double, Damped> with;
  Model<double, SelectableModel> selectable;
  ASSERT_EQ(plain.init(ref.params, ref.table), Status::ok);
  ASSERT_EQ(with.init(damped, ref.table), Status::ok);
  ASSERT_EQ(selectable.init(damped, ref.table), Status::ok);
  const StateVector<double> y = swinging_state();
  StateVector<double> a, b;
  Diagnostics<double> da, db;
  ASSERT_EQ(plain.derivatives(0.0, y, StillAir<double>{}, a, da) & step_flag::error_mask, 0u);
  ASSERT_EQ(with.derivatives(0.0, y, StillAir<double>{}, b, db) & step_flag::error_mask, 0u);
  // In still air the air moves past C at -(u, v, w): V_c = |(u, v, w)|.
  const double d0 = ref.params.canopy.nominal_diameter_m;
  const double s0 = kPi<double> * d0 * d0 / 4;
  const double rho = ref.params.environment.air_density_kg_m3;
  const double v = std::sqrt(1.2 * 1.2 + 0.7 * 0.7 + 7.5 * 7.5);
  const double qs = 0.5 * rho * v * v * s0;
  const double scale = qs * d0 * -0.6 * d0 / (2 * v);
  const Vector3<double> dm = db.moment_body_n_m - da.moment_body_n_m;
  EXPECT_NEAR(dm.x(), scale * 0.21, 1e-12 * std::fabs(scale));
  EXPECT_NEAR(dm.y(), scale * -0.34, 1e-12 * std::fabs(scale));
  EXPECT_EQ(dm.z(), 0.0);
  EXPECT_EQ(db.force_body_n, da.force_body_n);  // a moment, no force
  // The kinematics do not change (the accelerations do, through the mass
  // matrix: the payload below C couples the swing with u and v).
  for (int i : {state::theta, state::phi, state::psi, state::x1, state::y1, state::z1})
    EXPECT_EQ(b(i), a(i)) << i;
  EXPECT_GT(std::fabs(b(state::p) - a(state::p)), 1e-3);
  EXPECT_GT(std::fabs(b(state::q) - a(state::q)), 1e-3);
  // The selectable model's term, on at init, is the same bits.
  StateVector<double> c;
  Diagnostics<double> dc;
  ASSERT_EQ(selectable.derivatives(0.0, y, StillAir<double>{}, c, dc) & step_flag::error_mask, 0u);
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(c(i), b(i)) << i;
}

TEST(PitchDamping, ZeroIsThePapersModelBitForBit) {
  const auto ref = load_reference<double>("flat-circular-still-air.json");
  Parameters<double> zero = ref.params;
  zero.canopy.pitch_damping = 0.0;
  Simulator<double> a;  // the paper's model: no term compiled in
  Simulator<double, StillAir<double>, AttitudeForm::euler, Abm4, SelectableModel> b;
  Simulator<double, StillAir<double>, AttitudeForm::euler, Abm4, Damped> c;
  ASSERT_EQ(a.init(ref.params, ref.table, ref.initial, 0.01), Status::ok);
  ASSERT_EQ(b.init(zero, ref.table, ref.initial, 0.01), Status::ok);
  ASSERT_EQ(c.init(zero, ref.table, ref.initial, 0.01), Status::ok);
  for (int n = 0; n < 2000; ++n) {
    ASSERT_TRUE(a.step().ok());
    ASSERT_TRUE(b.step().ok());
    ASSERT_TRUE(c.step().ok());
  }
  for (int i = 0; i < kStateSize; ++i) {
    EXPECT_EQ(a.state()(i), b.state()(i)) << i;
    EXPECT_EQ(a.state()(i), c.state()(i)) << i;
  }
}

// The paper's unstable flat canopy (it swings without end, MODEL.md's
// reference drop): the largest theta from 5 to 15 s, released at 15 deg;
// 90 if the swing grows until the Euler angles' singularity ends the flight.
double swing_deg(double pitch_damping) {
  auto ref = load_reference<double>("flat-circular-still-air.json");
  ref.params.canopy.pitch_damping = pitch_damping;
  InitialState<double> x = ref.initial;
  x.theta_rad = deg_to_rad(15.0);
  Simulator<double, StillAir<double>, AttitudeForm::euler, Abm4, SelectableModel> sim;
  EXPECT_EQ(sim.init(ref.params, ref.table, x, 0.01), Status::ok);
  double largest = 0;
  for (int n = 1; n <= 1500; ++n) {
    const auto r = sim.step();
    if (r.status == Status::euler_singularity) return 90;
    if (!r.ok()) {
      ADD_FAILURE() << "step " << n << ": " << status_name(r.status);
      return 0;
    }
    if (n > 500) largest = std::max(largest, std::fabs(rad_to_deg(sim.state()(state::theta))));
  }
  return largest;
}

TEST(PitchDamping, NegativeDampsTheSwingAndPositiveFeedsIt) {
  const double none = swing_deg(0), damped = swing_deg(-0.5), fed = swing_deg(0.03);
  std::printf("largest theta from 5 to 15 s: %.2f deg (C_mq 0), %.2f (-0.5), %.2f (+0.03)\n", none,
              damped, fed);
  EXPECT_LT(damped, 0.8 * none) << damped << " " << none;
  EXPECT_GT(fed, 1.1 * none) << fed << " " << none;
}

TEST(PitchDamping, ANonFiniteValueIsRefusedByName) {
  const auto ref = load_reference<double>("aeroconical-still-air.json");
  Parameters<double> bad = ref.params;
  bad.canopy.pitch_damping = std::nan("");
  Model<double, SelectableModel> m;
  EXPECT_EQ(m.init(bad, ref.table), Status::canopy_pitch_damping_invalid);
  bad.canopy.pitch_damping = std::numeric_limits<double>::infinity();
  EXPECT_EQ(m.init(bad, ref.table), Status::canopy_pitch_damping_invalid);
  Model<double> paper;  // the check of the value comes first
  EXPECT_EQ(paper.init(bad, ref.table), Status::canopy_pitch_damping_invalid);
}

// A model without the term refuses a C_mq it would ignore, through the
// simulator too, and nothing of it is initialised.
TEST(PitchDamping, AModelWithoutTheTermRefusesIt) {
  const auto ref = load_reference<double>("aeroconical-still-air.json");
  Parameters<double> damped = ref.params;
  damped.canopy.pitch_damping = -1e-9;
  Model<double> paper;
  EXPECT_EQ(paper.init(damped, ref.table), Status::pitch_damping_not_in_model);
  EXPECT_FALSE(paper.initialised());
  Simulator<double> sim;
  EXPECT_EQ(sim.init(damped, ref.table, ref.initial, 0.01), Status::pitch_damping_not_in_model);
  EXPECT_FALSE(sim.step().ok());
  Model<double, Damped> with;
  EXPECT_EQ(with.init(damped, ref.table), Status::ok);
  EXPECT_NE(
      std::string(status_name(Status::pitch_damping_not_in_model)).find("canopy.pitch_damping"),
      std::string::npos);
}

}  // namespace
}  // namespace chutedyn
