// Kirchhoff's equations (Parameters::equations_of_motion = kirchhoff;
// lib/docs/kirchhoff.md) against their analytic properties: with no force
// and no moment the kinetic energy, the impulse's magnitude and the
// impulse-times-angular-impulse invariant are constants of the motion;
// the Munk moment is (M3 - M1) u w exactly; a massless canopy in
// accelerating air follows the air; a steady wind changes nothing in the
// air's frame; with M1 = M2 = M3 in still air the paper's equations and
// Kirchhoff's are the same equations (to rounding).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "chutedyn/sim/simulator.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename T>
class KirchhoffTest : public ::testing::Test {};
TYPED_TEST_SUITE(KirchhoffTest, Scalars, );

// No aerodynamic force (an all-zero table to 180 deg, no payload drag) and
// no gravity: the torque-free, force-free body in an ideal fluid.
// One for the program's life: a simulator keeps a view of its table.
template <typename S>
const AeroTableData<S>& zero_table() {
  static const AeroTableData<S> table = [] {
    AeroTableData<S> t;
    EXPECT_EQ(t.add_point(S(0), S(0), S(0), S(0)), Status::ok);
    EXPECT_EQ(t.add_point(kPi<S> / S(2), S(0), S(0), S(0)), Status::ok);
    EXPECT_EQ(t.add_point(kPi<S>, S(0), S(0), S(0)), Status::ok);
    return t;
  }();
  return table;
}

template <typename S>
Parameters<S> force_free(EquationsOfMotion eom) {
  Parameters<S> p = plain_parameters<S>();
  p.payload.drag_coefficient = S(0);
  p.environment.gravity_m_s2 = S(0);
  p.equations_of_motion = eom;
  return p;
}

// (p, h) = M nu: the impulse and the angular impulse about C, body axes.
template <typename S>
Vector6<S> impulse(const MassProperties<S>& mass, const StateVector<S>& y) {
  Vector6<S> nu;
  for (int i = 0; i < 6; ++i)
    nu(i) = y(i);
  return mass.mass_matrix * nu;
}

template <typename S>
double energy(const MassProperties<S>& mass, const StateVector<S>& y) {
  Vector6<S> nu;
  for (int i = 0; i < 6; ++i)
    nu(i) = y(i);
  return 0.5 * d(nu.dot(impulse(mass, y)));
}

template <typename S>
InitialState<S> tumbling() {
  InitialState<S> x;
  x.u_m_s = S(3);
  x.v_m_s = S(-1.5);
  x.w_m_s = S(7);
  x.p_rad_s = S(0.2);
  x.q_rad_s = S(-0.3);
  x.r_rad_s = S(0.5);
  x.theta_rad = S(0.1);
  return x;
}

struct Drift {
  double energy = 0, impulse = 0, invariant = 0;  // largest relative changes
};

// 20 s at 5 ms; the largest relative change of each constant.
template <typename S>
Drift fly_force_free(EquationsOfMotion eom) {
  AnySimulator<S> sim;
  EXPECT_EQ(sim.init(force_free<S>(eom), zero_table<S>(), tumbling<S>(), S(0.005)), Status::ok);
  const MassProperties<S> m = mass_properties_of(force_free<S>(eom));
  const auto invariants = [&](double& e, double& pn, double& ph) {
    const Vector6<S> ph6 = impulse(m, sim.state());
    e = energy(m, sim.state());
    pn = d(ph6.template head<3>().norm());
    ph = d(ph6.template head<3>().dot(ph6.template tail<3>()));
  };
  double e0, p0, h0;
  invariants(e0, p0, h0);
  Drift drift;
  for (int i = 0; i < 4000; ++i) {
    const StepResult<S> r = sim.step();
    EXPECT_TRUE(r.ok()) << status_name(r.status);
    double e, pn, ph;
    invariants(e, pn, ph);
    drift.energy = std::max(drift.energy, std::abs(e - e0) / e0);
    drift.impulse = std::max(drift.impulse, std::abs(pn - p0) / p0);
    drift.invariant = std::max(drift.invariant, std::abs(ph - h0) / (p0 * p0));
  }
  return drift;
}

// Kirchhoff's velocity products do no work (nu . C(nu) nu = 0), so the only
// change is the integrator's: ABM4's local error at 5 ms on rates of
// 0.5 rad/s is ~1e-11 of the state, times 4000 steps; float's rounding,
// ~6e-8 per step over 4000 steps (random walk ~ 60 x 6e-8, with the
// compensated sum less). The paper's products do work when M1 != M3
// (power (M1 - M3) Q U W + ...), and the energy drifts by percents: the
// test can tell the two apart.
TYPED_TEST(KirchhoffTest, ForceFreeMotionKeepsEnergyImpulseAndTheirInvariant) {
  using S = TypeParam;
  const double tol = is_float<S> ? 5e-6 : 1e-9;
  const Drift k = fly_force_free<S>(EquationsOfMotion::kirchhoff);
  EXPECT_LT(k.energy, tol);
  EXPECT_LT(k.impulse, tol);
  EXPECT_LT(k.invariant, tol);
  const Drift p = fly_force_free<S>(EquationsOfMotion::paper);

  EXPECT_GT(p.energy, 1e-2);
}

// u = V sin(alpha), w = V cos(alpha), no rotation, no force: the mass
// matrix times the accelerations is the Munk moment alone,
// M = (ma3 - ma1) u w = (k3 - k1) m_e V^2 sin(alpha) cos(alpha) about y.
TYPED_TEST(KirchhoffTest, MunkMomentIsTheAnalyticValue) {
  using S = TypeParam;
  Model<S, SelectableModel> model;
  ASSERT_EQ(model.init(force_free<S>(EquationsOfMotion::kirchhoff), zero_table<S>()), Status::ok);
  const MassProperties<S> mp = mass_properties_of(force_free<S>(EquationsOfMotion::kirchhoff));
  const double V = 7, alpha = 0.3;
  StateVector<S> y = StateVector<S>::Zero();
  y(state::u) = S(V * std::sin(alpha));
  y(state::w) = S(V * std::cos(alpha));
  StateVector<S> dydt;
  Diagnostics<S> diag;
  ASSERT_EQ(model.derivatives(S(0), y, StillAir<S>{}, dydt, diag) & step_flag::error_mask, 0u);
  Vector6<S> accel;
  for (int i = 0; i < 6; ++i)
    accel(i) = dydt(i);
  const Vector6<S> generalised = mp.mass_matrix * accel;
  const double expected =
      d(mp.k.k3 - mp.k.k1) * d(mp.included_mass_kg) * V * V * std::sin(alpha) * std::cos(alpha);
  EXPECT_GT(expected, 400.0);  // a real moment: 440 N m
  const double tol = (is_float<S> ? 1e-5 : 1e-12) * expected;
  EXPECT_NEAR(d(generalised(4)), expected, tol);
  for (int i : {0, 1, 2, 3, 5})
    EXPECT_NEAR(d(generalised(i)), 0.0, tol) << i;
  // Left to the table (table_includes_munk_moment): no moment at all.
  Parameters<S> in_table = force_free<S>(EquationsOfMotion::kirchhoff);
  in_table.table_includes_munk_moment = true;
  Model<S, SelectableModel> without;
  ASSERT_EQ(without.init(in_table, zero_table<S>()), Status::ok);
  (void)without.derivatives(S(0), y, StillAir<S>{}, dydt, diag);
  EXPECT_EQ(dydt(state::q), S(0));
  // The paper's equations have no such moment: without rotation, nothing.
  Model<S, SelectableModel> paper;
  ASSERT_EQ(paper.init(force_free<S>(EquationsOfMotion::paper), zero_table<S>()), Status::ok);
  (void)paper.derivatives(S(0), y, StillAir<S>{}, dydt, diag);
  EXPECT_EQ(dydt(state::q), S(0));
}

// Air accelerating uniformly at a (Earth axes), the canopy at rest in it at
// t = 0, no payload (A3 = 0, a diagonal mass matrix): the air's mass
// (1 + k_i) m_e is pushed at the air's acceleration, so each body-axis
// acceleration is ma_i (C_be a)_i / M_i. A canopy of almost no mass of its
// own follows the air. The paper's equations feel nothing.
template <typename S>
struct AcceleratingAir {
  Vector3<S> a;
  Vector3<S> operator()(S t_s, const Vector3<S>&) const { return t_s * a; }
};

TYPED_TEST(KirchhoffTest, AcceleratingAirAcceleratesTheAirMass) {
  using S = TypeParam;
  Parameters<S> p = force_free<S>(EquationsOfMotion::kirchhoff);
  p.payload.mass_kg = S(0);
  const AcceleratingAir<S> wind{Vector3<S>(S(2), S(-1), S(0.5))};
  StateVector<S> y = StateVector<S>::Zero();
  y(state::theta) = S(0.5);
  y(state::phi) = S(-0.3);
  y(state::psi) = S(1.1);
  const double tol = is_float<S> ? 2e-6 : 1e-13;
  for (double own_mass : {8.0, 1e-6}) {
    p.canopy.mass_kg = S(own_mass);
    Model<S, SelectableModel> model;
    ASSERT_EQ(model.init(p, zero_table<S>()), Status::ok);
    const MassProperties<S> mp = mass_properties_of(p);
    StateVector<S> dydt;
    Diagnostics<S> diag;
    ASSERT_EQ(model.derivatives(S(0), y, wind, dydt, diag) & step_flag::error_mask, 0u);
    const EulerTrig<S> e = EulerTrig<S>::from_angles(y(state::theta), y(state::phi), y(state::psi));
    const Vector3<S> a_body = body_to_earth(e).transpose() * wind.a;
    const double ma[3] = {d(mp.air_mass1_kg), d(mp.air_mass2_kg), d(mp.air_mass3_kg)};
    const double M[3] = {d(mp.M1), d(mp.M2), d(mp.M3)};
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(d(dydt(i)), ma[i] * d(a_body(i)) / M[i], tol * 3) << i;
      if (own_mass < 1) {  // follows the air to its mass ratio, 1e-6 / 45 kg
        EXPECT_NEAR(d(dydt(i)), d(a_body(i)), 1e-7 + tol * 3) << i;
      }
    }
  }
  p.equations_of_motion = EquationsOfMotion::paper;
  Model<S, SelectableModel> paper;
  ASSERT_EQ(paper.init(p, zero_table<S>()), Status::ok);
  StateVector<S> dydt;
  Diagnostics<S> diag;
  (void)paper.derivatives(S(0), y, wind, dydt, diag);
  EXPECT_EQ(dydt.template head<6>().cwiseAbs().maxCoeff(), S(0));
}

// A steady uniform wind changes nothing in the air's frame (Galilean
// invariance), rotating body included: the air-relative acceleration
// dv/dt + omega x w_b in the wind equals the still-air acceleration at
// v = v_r; the rates' accelerations are equal. This needs the -omega x w_b
// part of the wind's body-axis rate (leave it out and it fails).
TYPED_TEST(KirchhoffTest, SteadyWindChangesNothingInTheAirsFrame) {
  using S = TypeParam;
  const ReferenceCase<S> ref = load_reference<S>("aeroconical-still-air.json");
  Parameters<S> p = ref.params;
  p.equations_of_motion = EquationsOfMotion::kirchhoff;
  Model<S, SelectableModel> model;
  ASSERT_EQ(model.init(p, ref.table), Status::ok);
  const SteadyWind<S> wind{Vector3<S>(S(6), S(-3), S(1))};
  StateVector<S> y = tumbling<S>().to_vector();
  y(state::phi) = S(0.2);
  y(state::psi) = S(-0.7);
  const EulerTrig<S> e = EulerTrig<S>::from_angles(y(state::theta), y(state::phi), y(state::psi));
  const Vector3<S> wb = body_to_earth(e).transpose() * wind.velocity_earth_m_s;
  StateVector<S> y_air = y;  // the same motion relative to still air
  for (int i = 0; i < 3; ++i)
    y_air(i) = y(i) - wb(i);
  StateVector<S> f_wind, f_still;
  Diagnostics<S> diag;
  ASSERT_EQ(model.derivatives(S(0), y, wind, f_wind, diag) & step_flag::error_mask, 0u);
  ASSERT_EQ(model.derivatives(S(0), y_air, StillAir<S>{}, f_still, diag) & step_flag::error_mask,
            0u);
  const Vector3<S> w(y(state::p), y(state::q), y(state::r));
  const Vector3<S> w_cross_wb(w.y() * wb.z() - w.z() * wb.y(), w.z() * wb.x() - w.x() * wb.z(),
                              w.x() * wb.y() - w.y() * wb.x());
  const Vector3<S> relative = f_wind.template head<3>() + w_cross_wb;
  const double scale = d(f_still.template head<6>().cwiseAbs().maxCoeff());
  const double tol = (is_float<S> ? 2e-5 : 1e-12) * scale;
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(d(relative(i)), d(f_still(i)), tol) << i;
  for (int i = 3; i < 6; ++i)
    EXPECT_NEAR(d(f_wind(i)), d(f_still(i)), tol) << i;
}

// With M1 = M2 = M3 (k1 = k3) and still air the two are the same equations
// written with the products in another order: every derivative agrees to
// a few ulps of the largest term, and a 3-D drop of 20 s to rounding.
TYPED_TEST(KirchhoffTest, EqualMassesInStillAirAgreeWithThePaper) {
  using S = TypeParam;
  const ReferenceCase<S> ref = load_reference<S>("aeroconical-still-air.json");
  Parameters<S> paper = ref.params;
  paper.canopy.override_apparent_mass = true;
  paper.canopy.apparent_mass = {S(0.7), S(0.7), S(0.34), S(0)};
  Parameters<S> kirchhoff = paper;
  kirchhoff.equations_of_motion = EquationsOfMotion::kirchhoff;
  Model<S, SelectableModel> mp, mk;
  ASSERT_EQ(mp.init(paper, ref.table), Status::ok);
  ASSERT_EQ(mk.init(kirchhoff, ref.table), Status::ok);
  ASSERT_EQ(mass_properties_of(kirchhoff).M1, mass_properties_of(kirchhoff).M3);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> speed(-8, 8), rate(-1, 1), angle(-1.2, 1.2);
  const double eps = d(std::numeric_limits<S>::epsilon());
  for (int n = 0; n < 200; ++n) {
    StateVector<S> y;
    for (int i = 0; i < 3; ++i)
      y(i) = S(speed(rng));
    for (int i = 3; i < 6; ++i)
      y(i) = S(rate(rng));
    for (int i = 6; i < 9; ++i)
      y(i) = S(angle(rng));
    y.template tail<3>().setZero();
    StateVector<S> fp, fk;
    Diagnostics<S> diag;
    ASSERT_EQ(mp.derivatives(S(0), y, StillAir<S>{}, fp, diag) & step_flag::error_mask, 0u);
    ASSERT_EQ(mk.derivatives(S(0), y, StillAir<S>{}, fk, diag) & step_flag::error_mask, 0u);
    // The largest product entering an acceleration is ~M1 |v||omega| or the
    // force (|F| / M1 is ~g to 10 g); 64 ulps of it.
    const double scale = 64 * eps * (d(fp.template head<6>().cwiseAbs().maxCoeff()) + 10.0);
    for (int i = 0; i < kStateSize; ++i)
      EXPECT_NEAR(d(fk(i)), d(fp(i)), scale) << "state " << i << " sample " << n;
  }
  InitialState<S> x0 = ref.initial;
  x0.v_m_s = S(1);
  x0.phi_rad = S(0.2);
  x0.r_rad_s = S(0.1);
  AnySimulator<S> sp, sk;
  ASSERT_EQ(sp.init(paper, ref.table, x0, S(0.01)), Status::ok);
  ASSERT_EQ(sk.init(kirchhoff, ref.table, x0, S(0.01)), Status::ok);
  for (int i = 0; i < 2000; ++i) {
    ASSERT_TRUE(sp.step().ok());
    ASSERT_TRUE(sk.step().ok());
  }
  // The stable canopy damps the differences; what is left is rounding
  // carried through 2000 steps (position up to 150 m).
  const double tol = is_float<S> ? 2e-3 : 1e-9;
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_NEAR(d(sk.state()(i)), d(sp.state()(i)), tol * (1 + std::abs(d(sp.state()(i))))) << i;
}

// An unknown value is named; the choice enters the snapshot fingerprint
// (a Kirchhoff checkpoint does not restore into a paper simulator).
TYPED_TEST(KirchhoffTest, InvalidChoiceAndSnapshotFingerprint) {
  using S = TypeParam;
  Parameters<S> p = plain_parameters<S>();
  p.equations_of_motion = static_cast<EquationsOfMotion>(7);
  EXPECT_EQ(p.validate(), Status::equations_of_motion_invalid);
  p.equations_of_motion = EquationsOfMotion::paper;
  p.table_includes_munk_moment = true;  // means nothing without Kirchhoff: named, not ignored
  EXPECT_EQ(p.validate(), Status::equations_of_motion_invalid);
  p.table_includes_munk_moment = false;
  EXPECT_NE(std::string(status_name(Status::equations_of_motion_invalid)).find("kirchhoff"),
            std::string::npos);
  p.equations_of_motion = EquationsOfMotion::kirchhoff;
  AnySimulator<S> k, paper;
  ASSERT_EQ(k.init(p, plain_table<S>(), InitialState<S>{}, S(0.01)), Status::ok);
  p.equations_of_motion = EquationsOfMotion::paper;
  ASSERT_EQ(paper.init(p, plain_table<S>(), InitialState<S>{}, S(0.01)), Status::ok);
  unsigned char buffer[8192];
  ASSERT_EQ(k.snapshot(buffer, sizeof buffer), Status::ok);
  EXPECT_EQ(paper.restore(buffer, k.snapshot_size()), Status::snapshot_config_mismatch);
}

}  // namespace
}  // namespace chutedyn::test
