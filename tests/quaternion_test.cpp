// The quaternion attitude (Simulator<S, Wind, AttitudeForm::quaternion>;
// quaternion.hpp, lib/docs/quaternion.md): the same motion as the Euler
// form away from theta = 90 deg, a tumble through it where the Euler form
// stops with its status (against the exact rotation), unit norm after every
// step, the conversions, the state set at the singular attitude, and
// snapshots.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chutedyn/sim/simulator.hpp"
#include "test_support.hpp"

// Every member of both forms compiles (the firmware instantiates the
// Euler form explicitly).
template class chutedyn::Simulator<double, chutedyn::StillAir<double>,
                                   chutedyn::AttitudeForm::quaternion>;
template class chutedyn::Simulator<float, chutedyn::StillAir<float>, chutedyn::AttitudeForm::euler>;

namespace chutedyn::test {
namespace {

template <typename T>
class QuaternionTest : public ::testing::Test {};
TYPED_TEST_SUITE(QuaternionTest, Scalars, );

template <typename S>
using QuaternionSimulator = Simulator<S, StillAir<S>, AttitudeForm::quaternion>;

// The conversions: angles -> quaternion -> angles for random attitudes
// (theta within 89 deg of the singularity's side), the rotation matrices
// of both the same, and at theta = 90 deg exactly the rotation recovered
// (only phi - psi is defined there).
TYPED_TEST(QuaternionTest, ConversionsRoundTrip) {
  using S = TypeParam;
  const double tol = is_float<S> ? 2e-6 : 1e-14;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pitch(-1.55, 1.55), angle(-3.1, 3.1);
  for (int n = 0; n < 500; ++n) {
    const S theta = S(pitch(rng)), phi = S(angle(rng)), psi = S(angle(rng));
    const Quaternion<S> q = quaternion_from_euler(theta, phi, psi);
    EXPECT_NEAR(d(q.norm()), 1.0, tol);
    S c[9];
    quaternion_to_dcm(q(0), q(1), q(2), q(3), c);
    const Matrix3<S> e = body_to_earth(EulerTrig<S>::from_angles(theta, phi, psi));
    for (int i = 0; i < 9; ++i)
      EXPECT_NEAR(d(c[i]), d(e(i / 3, i % 3)), tol) << i;
    S t2, f2, p2;
    euler_from_quaternion<S>(q, phi + S(0.1), psi - S(0.1), t2, f2, p2);
    // theta's derivative of asin is large near 90 deg: cos(theta) ulps.
    EXPECT_NEAR(d(t2), d(theta), tol / std::cos(d(theta)));
    EXPECT_NEAR(d(f2), d(phi), tol / std::cos(d(theta)));
    EXPECT_NEAR(d(p2), d(psi), tol / std::cos(d(theta)));
  }
  // Continuation: an angle near +-pi is reported within half a turn of the
  // previous one, not wrapped.
  S t2, f2, p2;
  euler_from_quaternion<S>(quaternion_from_euler(S(0.2), S(3.1), S(-3.1)), S(-3.1), S(3.1), t2, f2,
                           p2);
  EXPECT_NEAR(d(f2), 3.1 - 2 * kPi<double>, 10 * tol);
  EXPECT_NEAR(d(p2), -3.1 + 2 * kPi<double>, 10 * tol);
  // Gimbal lock: the rotation, not the angles, is what must come back.
  for (double sign : {1.0, -1.0}) {
    const S theta = S(sign * kPi<double> / 2);
    const Quaternion<S> q = quaternion_from_euler(theta, S(0.7), S(-0.4));
    euler_from_quaternion<S>(q, S(0), S(-0.4), t2, f2, p2);
    S c[9];
    quaternion_to_dcm(q(0), q(1), q(2), q(3), c);
    const Matrix3<S> e = body_to_earth(EulerTrig<S>::from_angles(t2, f2, p2));
    for (int i = 0; i < 9; ++i)
      EXPECT_NEAR(d(c[i]), d(e(i / 3, i % 3)), 1e3 * tol) << sign << " " << i;
  }
}

// A 3-D swing of the stable canopy (heading turning, roll and pitch
// +-15 deg) for 20 s: both forms integrate the same equations, so the
// states agree to the integration error (ABM4 at 10 ms: ~1e-9; float's
// rounding ~1e-4 of the state through 2000 steps).
TYPED_TEST(QuaternionTest, SameMotionAsTheEulerFormAwayFromTheSingularity) {
  using S = TypeParam;
  const ReferenceCase<S> ref = load_reference<S>("aeroconical-still-air.json");
  InitialState<S> x0 = ref.initial;
  x0.phi_rad = S(0.25);
  x0.theta_rad = S(0.2);
  x0.psi_rad = S(3.0);  // crosses +-pi as it turns: the view must continue
  x0.r_rad_s = S(0.3);
  x0.v_m_s = S(1);
  Simulator<S> euler;
  QuaternionSimulator<S> quat;
  ASSERT_EQ(euler.init(ref.params, ref.table, x0, S(0.01)), Status::ok);
  ASSERT_EQ(quat.init(ref.params, ref.table, x0, S(0.01)), Status::ok);
  EXPECT_EQ(quat.state(), euler.state());
  const double tol = is_float<S> ? 2e-3 : 2e-8;
  double psi_span = 0;
  for (int i = 0; i < 2000; ++i) {
    ASSERT_TRUE(euler.step().ok());
    ASSERT_TRUE(quat.step().ok());
    psi_span = std::max(psi_span, d(euler.state()(state::psi)));
    if (i % 100 != 99) continue;
    for (int k = 0; k < kStateSize; ++k)
      ASSERT_NEAR(d(quat.state()(k)), d(euler.state()(k)),
                  tol * (1 + std::abs(d(euler.state()(k)))))
          << "state " << k << " at step " << i;
    EXPECT_NEAR(d(quat.outputs().attitude_rad), d(euler.outputs().attitude_rad), tol);
  }
  EXPECT_GT(psi_span, kPi<double>);  // the heading did pass +pi
}

// Pure pitching at Q = 1 rad/s from theta = 80 deg with no force and no
// moment (zero table, no payload drag or mass, g = 0): Q stays constant and
// the exact attitude is a rotation by theta0 + Q t about y. The Euler form
// stops at the step that would cross 90 deg with euler_singularity, its
// state before the step kept; the quaternion form follows the exact
// rotation through it, to 1e-10 (ABM4's error on a 1 rad/s rotation at
// 1 ms), unit norm after every step, and then reports the 3-2-1 angles of
// a rotation past 90 deg: theta = 180 deg - angle, phi = psi = 180 deg.
TYPED_TEST(QuaternionTest, TumblesThroughNinetyDegreesWhereTheEulerFormStops) {
  using S = TypeParam;
  Parameters<S> p = plain_parameters<S>();
  p.payload.mass_kg = S(0);
  p.payload.drag_coefficient = S(0);
  p.environment.gravity_m_s2 = S(0);
  AeroTableData<S> zero;
  EXPECT_EQ(zero.add_point(S(0), S(0), S(0), S(0)), Status::ok);
  EXPECT_EQ(zero.add_point(kPi<S>, S(0), S(0), S(0)), Status::ok);
  InitialState<S> x0;
  x0.theta_rad = deg_to_rad(S(80));
  x0.q_rad_s = S(1);
  const S h = S(0.001);
  Simulator<S> euler;
  QuaternionSimulator<S> quat;
  ASSERT_EQ(euler.init(p, zero, x0, h), Status::ok);
  ASSERT_EQ(quat.init(p, zero, x0, h), Status::ok);
  const double eps = d(std::numeric_limits<S>::epsilon());
  const double tol = is_float<S> ? 2e-5 : 1e-10;
  int euler_stopped_at = -1;
  for (int i = 1; i <= 1000; ++i) {  // 1 s: 80 deg + 57.3 deg
    if (euler_stopped_at < 0) {
      const StateVector<S> before = euler.state();
      const StepResult<S> r = euler.step();
      if (!r.ok()) {
        EXPECT_EQ(r.status, Status::euler_singularity);
        EXPECT_EQ(euler.state(), before);
        euler_stopped_at = i;
      }
    }
    ASSERT_TRUE(quat.step().ok()) << i;
    const Quaternion<S> q = quat.attitude_quaternion();
    EXPECT_NEAR(d(q.norm()), 1.0, 4 * eps);
    const double angle = 80 * kPi<double> / 180 + i * d(h);
    EXPECT_NEAR(d(quat.outputs().attitude_rad), angle, tol) << i;
    // q = +-(cos(angle / 2), 0, sin(angle / 2), 0)
    const double sign = d(q(0)) * std::cos(angle / 2) >= 0 ? 1 : -1;
    EXPECT_NEAR(sign * d(q(0)), std::cos(angle / 2), tol);
    EXPECT_NEAR(sign * d(q(2)), std::sin(angle / 2), tol);
    EXPECT_NEAR(d(q(1)), 0.0, tol);
    EXPECT_NEAR(d(q(3)), 0.0, tol);
  }
  // The Euler form stopped within a few steps of 90 deg (its cos limit).
  const int crossing =
      static_cast<int>(std::ceil((kPi<double> / 2 - 80 * kPi<double> / 180) / d(h)));
  EXPECT_GT(euler_stopped_at, crossing - 20);
  EXPECT_LE(euler_stopped_at, crossing + 1);
  const StateVector<S>& y = quat.state();
  const double final_angle = 80 * kPi<double> / 180 + 1.0;
  EXPECT_NEAR(d(y(state::theta)), kPi<double> - final_angle, 1e3 * tol);
  EXPECT_NEAR(std::abs(d(y(state::phi))), kPi<double>, 1e3 * tol);
  EXPECT_NEAR(std::abs(d(y(state::psi))), kPi<double>, 1e3 * tol);
}

// The state can be set (or started) at theta = 90 deg exactly in the
// quaternion form; the Euler form refuses it with its status.
TYPED_TEST(QuaternionTest, StartsAtTheSingularAttitude) {
  using S = TypeParam;
  const ReferenceCase<S> ref = load_reference<S>("aeroconical-still-air.json");
  InitialState<S> x0 = ref.initial;
  x0.theta_rad = kPi<S> / S(2);
  Simulator<S> euler;
  QuaternionSimulator<S> quat;
  EXPECT_EQ(euler.init(ref.params, ref.table, x0, S(0.01)), Status::euler_singularity);
  ASSERT_EQ(quat.init(ref.params, ref.table, x0, S(0.01)), Status::ok);
  for (int i = 0; i < 300; ++i)
    ASSERT_TRUE(quat.step().ok()) << i;
  // Hung from its side, the canopy swings back toward the vertical.
  EXPECT_LT(d(quat.outputs().attitude_rad), 1.2);
}

// Snapshot and restore repeat the run bit for bit; a quaternion snapshot
// is not restored into an Euler simulator.
TYPED_TEST(QuaternionTest, SnapshotRepeatsTheRunAndFormIsChecked) {
  using S = TypeParam;
  const ReferenceCase<S> ref = load_reference<S>("flat-circular-still-air.json");
  QuaternionSimulator<S> a, b;
  ASSERT_EQ(a.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  ASSERT_EQ(b.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  for (int i = 0; i < 150; ++i)
    ASSERT_TRUE(a.step().ok());
  unsigned char buffer[8192];
  ASSERT_LE(a.snapshot_size(), sizeof buffer);
  ASSERT_EQ(a.snapshot(buffer, sizeof buffer), Status::ok);
  ASSERT_EQ(b.restore(buffer, a.snapshot_size()), Status::ok);
  for (int i = 0; i < 150; ++i) {
    ASSERT_TRUE(a.step().ok());
    ASSERT_TRUE(b.step().ok());
  }
  EXPECT_EQ(a.state(), b.state());
  EXPECT_EQ(a.attitude_quaternion(), b.attitude_quaternion());
  Simulator<S> euler;
  ASSERT_EQ(euler.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  EXPECT_NE(euler.restore(buffer, a.snapshot_size()), Status::ok);
}

}  // namespace
}  // namespace chutedyn::test
