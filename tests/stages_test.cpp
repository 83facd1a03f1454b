// Each stage of the right-hand side (model/model.hpp) on its own, against
// MODEL.md's formulas written out here in long double: the kinematics
// (section 1), the air data, density, canopy, payload and weight loads
// (section 4) and the equations of motion (section 3).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_support.hpp"

// The references are written in long double on purpose: every float or
// double the stages use is widened into them, exactly (a widening loses
// nothing). Clang's -Wdouble-promotion, which also flags double to long
// double, would make each of those a cast; this file alone turns it off.
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wdouble-promotion"
#endif

namespace chutedyn::test {
namespace {

using LD = long double;

template <typename Scalar>
class StagesTest : public ::testing::Test {};
TYPED_TEST_SUITE(StagesTest, Scalars, );

template <typename S>
double tolerance(double scale) {
  return 64 * d(std::numeric_limits<S>::epsilon()) * scale;
}

// A state with every component in play.
template <typename S>
StateVector<S> busy_state() {
  StateVector<S> y;
  y << S(2.5), S(-1.2), S(18), S(0.3), S(-0.25), S(0.4), S(0.35), S(-0.2), S(0.9), S(12), S(-7),
      S(150);
  return y;
}

// C_eb of MODEL.md section 1.
Eigen::Matrix<LD, 3, 3> c_eb(LD theta, LD phi, LD psi) {
  const LD ct = std::cos(theta), st = std::sin(theta), cf = std::cos(phi), sf = std::sin(phi),
           cp = std::cos(psi), sp = std::sin(psi);
  Eigen::Matrix<LD, 3, 3> c;
  c << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,  //
      ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,   //
      -st, sf * ct, cf * ct;
  return c;
}

TYPED_TEST(StagesTest, KinematicsGiveTheDirectionCosinesAndEquationThree) {
  using S = TypeParam;
  const StateVector<S> y = busy_state<S>();
  std::uint32_t flags = 0;
  const auto f = EulerKinematics<S>::frame(y, flags);
  EXPECT_EQ(flags, 0u);
  const auto c = c_eb(y(state::theta), y(state::phi), y(state::psi));
  const S got[9] = {f.c00, f.c01, f.c02, f.c10, f.c11, f.c12, f.c20, f.c21, f.c22};
  for (int i = 0; i < 9; ++i)
    EXPECT_NEAR(d(got[i]), static_cast<double>(c(i / 3, i % 3)), tolerance<S>(1)) << i;
  StateVector<S> dydt = StateVector<S>::Zero();
  EulerKinematics<S>::rates(f, y, dydt);
  const LD P = y(state::p), Q = y(state::q), R = y(state::r), th = y(state::theta),
           ph = y(state::phi);
  EXPECT_NEAR(d(dydt(state::theta)), static_cast<double>(Q * std::cos(ph) - R * std::sin(ph)),
              tolerance<S>(1));
  EXPECT_NEAR(d(dydt(state::phi)),
              static_cast<double>(P + (Q * std::sin(ph) + R * std::cos(ph)) * std::tan(th)),
              tolerance<S>(1));
  EXPECT_NEAR(d(dydt(state::psi)),
              static_cast<double>((Q * std::sin(ph) + R * std::cos(ph)) / std::cos(th)),
              tolerance<S>(1));
  const Eigen::Matrix<LD, 3, 1> uvw(y(state::u), y(state::v), y(state::w));
  const Eigen::Matrix<LD, 3, 1> earth = c * uvw;
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(d(dydt(state::x1 + i)), static_cast<double>(earth(i)), tolerance<S>(20)) << i;
  // The quaternion form gives the same rotation.
  QuaternionStateVector<S> q;
  q.template head<6>() = y.template head<6>();
  q.template segment<4>(qstate::q0) =
      quaternion_from_euler(y(state::theta), y(state::phi), y(state::psi));
  q.template tail<3>() = y.template tail<3>();
  const auto fq = QuaternionKinematics<S>::frame(q, flags);
  const S gq[9] = {fq.c00, fq.c01, fq.c02, fq.c10, fq.c11, fq.c12, fq.c20, fq.c21, fq.c22};
  for (int i = 0; i < 9; ++i)
    EXPECT_NEAR(d(gq[i]), static_cast<double>(c(i / 3, i % 3)), tolerance<S>(2)) << i;
  // At theta = 90 deg the Euler form flags the singularity.
  StateVector<S> vertical = y;
  vertical(state::theta) = kPi<S> / S(2);
  flags = 0;
  (void)EulerKinematics<S>::frame(vertical, flags);
  EXPECT_NE(flags & step_flag::euler_singularity, 0u);
}

TYPED_TEST(StagesTest, AirDataIsTheVelocityRelativeToTheWindAtEachPoint) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  AirDataStage<S> stage;
  ASSERT_EQ(stage.init(ref.params), Status::ok);
  const StateVector<S> y = busy_state<S>();
  std::uint32_t flags = 0;
  const auto f = EulerKinematics<S>::frame(y, flags);
  // A wind that varies with height, so that the payload (l below C) sees
  // another one than the canopy.
  WindProfile<S> wind;
  ASSERT_EQ(wind.add_point(S(-500), Vector3<S>(S(4), S(-2), S(0.5))), Status::ok);
  ASSERT_EQ(wind.add_point(S(0), Vector3<S>(S(-3), S(6), S(-0.5))), Status::ok);
  const AirData<S> a = stage.evaluate(S(0), f, wind, false, flags);
  EXPECT_EQ(flags, 0u);
  const auto c = c_eb(y(state::theta), y(state::phi), y(state::psi));
  const LD l = ref.params.payload.distance_m;
  const Eigen::Matrix<LD, 3, 1> x_c(y(state::x1), y(state::y1), y(state::z1));
  const Eigen::Matrix<LD, 3, 1> x_p = x_c + c * Eigen::Matrix<LD, 3, 1>(0, 0, l);
  const auto wind_at_height = [](LD z) {  // the profile, h = -z
    const LD frac = (-z + 500) / 500;
    return Eigen::Matrix<LD, 3, 1>(4 + frac * (-7), -2 + frac * 8, 0.5L - frac);
  };
  const LD U = y(state::u), V = y(state::v), W = y(state::w), P = y(state::p), Q = y(state::q);
  const Eigen::Matrix<LD, 3, 1> rel_c =
      Eigen::Matrix<LD, 3, 1>(U, V, W) - c.transpose() * wind_at_height(x_c.z());
  const Eigen::Matrix<LD, 3, 1> rel_p =
      Eigen::Matrix<LD, 3, 1>(U + Q * l, V - P * l, W) - c.transpose() * wind_at_height(x_p.z());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(d(a.rel_c(i)), static_cast<double>(rel_c(i)), tolerance<S>(20)) << i;
    EXPECT_NEAR(d(a.rel_p(i)), static_cast<double>(rel_p(i)), tolerance<S>(20)) << i;
  }
  // A wind that is not finite is flagged and taken as zero.
  SteadyWind<S> bad;
  bad.velocity_earth_m_s = Vector3<S>(std::numeric_limits<S>::quiet_NaN(), 0, 0);
  flags = 0;
  const AirData<S> b = stage.evaluate(S(0), f, bad, false, flags);
  EXPECT_NE(flags & step_flag::wind_not_finite, 0u);
  EXPECT_TRUE(std::isfinite(d(b.rel_c.sum())));
}

TYPED_TEST(StagesTest, DensityIsTheConstantOrTheStandardAtmosphereAtEachAltitude) {
  using S = TypeParam;
  Parameters<S> p = load_reference<S>("flat-circular-still-air.json").params;
  const double s0 = kPi<double> * d(p.canopy.nominal_diameter_m * p.canopy.nominal_diameter_m) / 4;
  const double cdp_sp = d(p.payload.drag_coefficient * p.payload.reference_area_m2);
  std::uint32_t flags = 0;
  const StateVector<S> y = busy_state<S>();
  const auto f = EulerKinematics<S>::frame(y, flags);
  ConstantDensity<S> constant;
  ASSERT_EQ(constant.init(p), Status::ok);
  const DensityFactors<S> k = constant.at(f, flags);
  EXPECT_NEAR(d(k.half_rho_s0), 1.225 * s0 / 2, tolerance<S>(30));
  EXPECT_NEAR(d(k.half_rho_cdp_sp), 1.225 * cdp_sp / 2, tolerance<S>(1));
  EXPECT_EQ(StandardAtmosphere<S>().init(p), Status::atmosphere_not_in_model);
  p.environment.atmosphere = AtmosphereModel::us1976;
  p.environment.origin_altitude_msl_m = S(3000);
  EXPECT_EQ(ConstantDensity<S>().init(p), Status::atmosphere_not_in_model);
  StandardAtmosphere<S> standard;
  ASSERT_EQ(standard.init(p), Status::ok);
  const DensityFactors<S> a = standard.at(f, flags);
  EXPECT_EQ(flags, 0u);
  const double h_c = 3000 - d(y(state::z1));
  const double h_p = h_c - d(p.payload.distance_m) * d(f.c22);
  const double rho_c = d(Us1976Atmosphere<S>::at(S(h_c)).density_kg_m3);
  const double rho_p = d(Us1976Atmosphere<S>::at(S(h_p)).density_kg_m3);
  EXPECT_NEAR(d(a.half_rho_s0), rho_c * s0 / 2, tolerance<S>(30));
  EXPECT_NEAR(d(a.half_rho_cdp_sp), rho_p * cdp_sp / 2, tolerance<S>(1));
  EXPECT_GT(rho_p, rho_c);  // the payload hangs below the canopy
}

TYPED_TEST(StagesTest, CanopyLoadsAreTheTablesForceAndMoment) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  TableCanopy<S> canopy;
  ASSERT_EQ(canopy.init(ref.params, ref.table), Status::ok);
  const Vector3<S> rel(S(3), S(-4), S(17));  // alpha = atan2(5, 17)
  const S half_rho_s0 = S(20);
  std::uint32_t flags = 0;
  const CanopyLoads<S> c = canopy.loads(rel, half_rho_s0, flags);
  EXPECT_EQ(flags, 0u);
  const LD lateral = 5, alpha = std::atan2(lateral, LD(17)), q_s0 = 20.0L * (9 + 16 + 289);
  EXPECT_NEAR(d(c.alpha_rad), static_cast<double>(alpha), tolerance<S>(1));
  // INITL at the two table points either side, then linear in alpha.
  const host::Case& spec = ref.spec;
  std::size_t i = 0;
  while (spec.table[i + 1].alpha_deg * kPi<double> / 180 < static_cast<double>(alpha))
    ++i;
  const LD d_over_d0 =
      LD(d(ref.params.canopy.apex_to_centroid_m)) / LD(d(ref.params.canopy.nominal_diameter_m));
  const auto initl = [&](std::size_t k, LD& cn, LD& ct, LD& cm) {
    const LD a = spec.table[k].alpha_deg * 3.14159265358979323846264338327950288L / 180;
    cn = spec.table[k].cl * std::cos(a) + spec.table[k].cd * std::sin(a);
    ct = spec.table[k].cd * std::cos(a) - spec.table[k].cl * std::sin(a);
    cm = spec.table[k].cm_apex - d_over_d0 * cn;
    return a;
  };
  LD cn0, ct0, cm0, cn1, ct1, cm1;
  const LD a0 = initl(i, cn0, ct0, cm0), a1 = initl(i + 1, cn1, ct1, cm1);
  const LD w = (alpha - a0) / (a1 - a0);
  const LD cn = cn0 + w * (cn1 - cn0), ct = ct0 + w * (ct1 - ct0), cm = cm0 + w * (cm1 - cm0);
  const LD ex = 3 / lateral, ey = -4 / lateral;
  const LD d0 = d(ref.params.canopy.nominal_diameter_m);
  const Eigen::Matrix<LD, 3, 1> force(-q_s0 * cn * ex, -q_s0 * cn * ey, -q_s0 * ct);
  const Eigen::Matrix<LD, 3, 1> moment(q_s0 * d0 * cm * ey, -q_s0 * d0 * cm * ex, 0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(d(c.force_n(k)), static_cast<double>(force(k)), tolerance<S>(2000)) << k;
    EXPECT_NEAR(d(c.moment_n_m(k)), static_cast<double>(moment(k)), tolerance<S>(5000)) << k;
  }
  // Axial flow: no lateral force and no moment.
  const CanopyLoads<S> axial = canopy.loads(Vector3<S>(0, 0, S(17)), half_rho_s0, flags);
  EXPECT_EQ(d(axial.force_n.x()), 0.0);
  EXPECT_EQ(d(axial.moment_n_m.norm()), 0.0);
  // Moving backwards, past the table: flagged.
  flags = 0;
  (void)canopy.loads(Vector3<S>(S(1), 0, S(-10)), half_rho_s0, flags);
  EXPECT_NE(flags & step_flag::table_range_left, 0u);
}

TYPED_TEST(StagesTest, PayloadDragAndWeightAreSectionFoursFormulas) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  const Parameters<S>& p = ref.params;
  PayloadLoads<S> payload;
  ASSERT_EQ(payload.init(p), Status::ok);
  const Vector3<S> v(S(1.5), S(-2), S(20));
  const Loads<S> lp = payload.loads(v, S(0.3));
  const LD speed = std::sqrt(LD(1.5) * 1.5L + 4 + 400), l = d(p.payload.distance_m);
  const Eigen::Matrix<LD, 3, 1> fp = -0.3L * speed * Eigen::Matrix<LD, 3, 1>(1.5L, -2, 20);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(d(lp.force_n(k)), static_cast<double>(fp(k)), tolerance<S>(200)) << k;
  EXPECT_NEAR(d(lp.moment_n_m.x()), static_cast<double>(-l * fp.y()), tolerance<S>(1000));
  EXPECT_NEAR(d(lp.moment_n_m.y()), static_cast<double>(l * fp.x()), tolerance<S>(1000));
  EXPECT_EQ(d(lp.moment_n_m.z()), 0.0);

  const MassProperties<S> mass = mass_properties_of(p);
  Weight<S> weight;
  ASSERT_EQ(weight.init(p, mass), Status::ok);
  std::uint32_t flags = 0;
  const StateVector<S> y = busy_state<S>();
  const WeightLoad<S> g = weight.load(EulerKinematics<S>::frame(y, flags));
  const LD th = y(state::theta), ph = y(state::phi), g0 = d(p.environment.gravity_m_s2);
  const Eigen::Matrix<LD, 3, 1> g_b(-g0 * std::sin(th), g0 * std::sin(ph) * std::cos(th),
                                    g0 * std::cos(ph) * std::cos(th));
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(d(g.gravity_m_s2(k)), static_cast<double>(g_b(k)), tolerance<S>(10)) << k;
  EXPECT_NEAR(d(g.mass_kg), d(p.canopy.mass_kg + p.payload.mass_kg), tolerance<S>(100));
  const LD a3 = d(p.payload.mass_kg) * l;
  EXPECT_NEAR(d(g.moment_n_m.x()), static_cast<double>(-a3 * g_b.y()), tolerance<S>(5000));
  EXPECT_NEAR(d(g.moment_n_m.y()), static_cast<double>(a3 * g_b.x()), tolerance<S>(5000));
}

// Eq. (1) as MODEL.md writes it, for accelerations (dU .. dR) the stage
// returned: the residual of each line relative to the largest term.
template <typename S>
double equation_one_residual(const MassProperties<S>& m, const StateVector<S>& y,
                             const Vector3<S>& force, const Vector3<S>& moment,
                             const StateVector<S>& f) {
  const LD U = y(0), V = y(1), W = y(2), P = y(3), Q = y(4), R = y(5);
  const LD dU = f(0), dV = f(1), dW = f(2), dP = f(3), dQ = f(4), dR = f(5);
  const LD M1 = m.M1, M2 = m.M2, M3 = m.M3, I1 = m.I1, I2 = m.I2, I3 = m.I3, A3 = m.A3;
  const LD r[6] = {force.x() - (M1 * (dU - R * V + Q * W) + (R * P + dQ) * A3),
                   force.y() - (M2 * (dV - P * W + R * U) + (R * Q - dP) * A3),
                   force.z() - (M3 * (dW - Q * U + P * V) - (P * P + Q * Q) * A3),
                   moment.x() - (I1 * dP - (dV - P * W + R * U) * A3 - (I2 - I3) * Q * R),
                   moment.y() - (I2 * dQ + (dU - R * V + Q * W) * A3 + (I1 - I3) * R * P),
                   moment.z() - (I3 * dR + (I2 - I1) * P * Q)};
  double worst = 0;
  for (LD x : r)
    worst = std::max(worst, static_cast<double>(std::abs(x)));
  return worst / (1 + static_cast<double>(force.norm() + moment.norm()));
}

TYPED_TEST(StagesTest, PaperEquationsSolveEquationOne) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  const MassProperties<S> m = mass_properties_of(ref.params);
  PaperEquations<S> eq;
  ASSERT_EQ(eq.init(ref.params, m), Status::ok);
  std::uint32_t flags = 0;
  const StateVector<S> y = busy_state<S>();
  const auto f = EulerKinematics<S>::frame(y, flags);
  const Vector3<S> force(S(120), S(-80), S(-900)), moment(S(40), S(-300), S(5));
  StateVector<S> dydt = StateVector<S>::Zero();
  eq.accelerations(f, AirData<S>{}, force, moment, dydt);
  EXPECT_LT(equation_one_residual(m, y, force, moment, dydt), tolerance<S>(50));
  Parameters<S> k = ref.params;
  k.equations_of_motion = EquationsOfMotion::kirchhoff;
  EXPECT_EQ(PaperEquations<S>().init(k, m), Status::equations_of_motion_not_in_model);
  EXPECT_EQ(KirchhoffEquations<S>().init(ref.params, m), Status::equations_of_motion_not_in_model);
}

// With equal apparent masses along and across the axis, in still air, the
// air's momentum is parallel to the velocity (no Munk moment) and
// Kirchhoff's equations are the paper's.
TYPED_TEST(StagesTest, KirchhoffEquationsAreThePapersWithEqualAxesInStillAir) {
  using S = TypeParam;
  Parameters<S> p = load_reference<S>("flat-circular-still-air.json").params;
  p.canopy.override_apparent_mass = true;
  p.canopy.apparent_mass = {S(0.5), S(0.5), S(0.3), S(0)};
  const MassProperties<S> m = mass_properties_of(p);
  PaperEquations<S> paper;
  ASSERT_EQ(paper.init(p, m), Status::ok);
  p.equations_of_motion = EquationsOfMotion::kirchhoff;
  KirchhoffEquations<S> kirchhoff;
  ASSERT_EQ(kirchhoff.init(p, m), Status::ok);
  std::uint32_t flags = 0;
  const StateVector<S> y = busy_state<S>();
  const auto f = EulerKinematics<S>::frame(y, flags);
  AirData<S> air;
  air.rel_c = Vector3<S>(f.U, f.V, f.W);
  const Vector3<S> force(S(120), S(-80), S(-900)), moment(S(40), S(-300), S(5));
  StateVector<S> a = StateVector<S>::Zero(), b = StateVector<S>::Zero();
  paper.accelerations(f, air, force, moment, a);
  kirchhoff.accelerations(f, air, force, moment, b);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(d(b(i)), d(a(i)), tolerance<S>(1 + std::abs(d(a(i))))) << i;
}

// The whole model is the stages in sequence: its derivatives are the
// stages' results put together as MODEL.md says.
TYPED_TEST(StagesTest, TheModelIsItsStagesInSequence) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Model<S> model;
  ASSERT_EQ(model.init(ref.params, ref.table), Status::ok);
  const StateVector<S> y = busy_state<S>();
  StateVector<S> dydt;
  Diagnostics<S> diag;
  ASSERT_EQ(model.derivatives(S(1), y, StillAir<S>{}, dydt, diag) & step_flag::error_mask, 0u);
  const MassProperties<S> m = mass_properties_of(ref.params);
  EXPECT_LT(equation_one_residual(m, y, diag.force_body_n, diag.moment_body_n_m, dydt),
            tolerance<S>(50));
  std::uint32_t flags = 0;
  const auto f = EulerKinematics<S>::frame(y, flags);
  StateVector<S> rates = StateVector<S>::Zero();
  EulerKinematics<S>::rates(f, y, rates);
  for (int i = state::theta; i < kStateSize; ++i)
    EXPECT_EQ(d(dydt(i)), d(rates(i))) << i;
  // The paper's model does not compile the options in.
  Parameters<S> k = ref.params;
  k.equations_of_motion = EquationsOfMotion::kirchhoff;
  EXPECT_EQ(model.init(k, ref.table), Status::equations_of_motion_not_in_model);
  Parameters<S> a = ref.params;
  a.environment.atmosphere = AtmosphereModel::us1976;
  EXPECT_EQ(model.init(a, ref.table), Status::atmosphere_not_in_model);
  Model<S, SelectableModel> any;
  EXPECT_EQ(any.init(k, ref.table), Status::ok);
  EXPECT_EQ(any.init(a, ref.table), Status::ok);
}

}  // namespace
}  // namespace chutedyn::test
