// AIR and FORCES (MODEL.md section 4) and the kinematics (eq. 3), written out
// again from the text, in double, for a state where every term is non-zero:
// the model's forces, moments and derivatives must be these.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename Scalar>
class ForcesTest : public ::testing::Test {};
TYPED_TEST_SUITE(ForcesTest, Scalars, );

// Linear interpolation of the converted coefficients straight from the
// table rows (alpha in degrees), as MODEL.md states them.
struct Coefficients {
  double cn, ct, cm;
};
Coefficients by_hand(const host::Case& c, double alpha_rad) {
  const auto convert = [&](const host::TableRow& r) {
    const double a = r.alpha_deg * kPi<double> / 180;
    const double cn = r.cl * std::cos(a) + r.cd * std::sin(a);
    const double ct = r.cd * std::cos(a) - r.cl * std::sin(a);
    return Coefficients{
        cn, ct,
        r.cm_apex - c.params.canopy.apex_to_centroid_m / c.params.canopy.nominal_diameter_m * cn};
  };
  const double deg = alpha_rad * 180 / kPi<double>;
  size_t i = 0;
  while (i + 2 < c.table.size() && c.table[i + 1].alpha_deg <= deg)
    ++i;
  const double f = (deg - c.table[i].alpha_deg) / (c.table[i + 1].alpha_deg - c.table[i].alpha_deg);
  const Coefficients a = convert(c.table[i]), b = convert(c.table[i + 1]);
  return {a.cn + f * (b.cn - a.cn), a.ct + f * (b.ct - a.ct), a.cm + f * (b.cm - a.cm)};
}

TYPED_TEST(ForcesTest, ForcesMomentsAndKinematicsAreMODELsFormulas) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  const host::Case& c = ref.spec;
  Model<S> model;
  ASSERT_EQ(model.init(ref.params, ref.table), Status::ok);
  SteadyWind<S> wind;
  wind.velocity_earth_m_s = Vector3<S>(S(2.5), S(-1.5), S(0.8));
  StateVector<S> ys;
  ys << S(3), S(-2), S(9), S(0.4), S(-0.3), S(0.7), S(0.3), S(-0.2), S(0.5), S(10), S(-5), S(40);
  StateVector<S> f;
  Diagnostics<S> diag;
  ASSERT_EQ(model.derivatives(S(0), ys, wind, f, diag) & step_flag::error_mask, 0u);

  // By hand.
  const StateVector<double> y = ys.template cast<double>();
  const double U = y(0), V = y(1), W = y(2), P = y(3), Q = y(4), R = y(5);
  const double th = y(6), ph = y(7), ps = y(8);
  const double ct = std::cos(th), st = std::sin(th), cf = std::cos(ph), sf = std::sin(ph),
               cp = std::cos(ps), sp = std::sin(ps);
  Matrix3<double> ceb;
  ceb << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,  //
      ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,     //
      -st, sf * ct, cf * ct;
  const Vector3<double> w_e(2.5, -1.5, 0.8);
  const Vector3<double> w_b = ceb.transpose() * w_e;
  const double rho = c.params.environment.air_density_kg_m3, l = c.params.payload.distance_m,
               g = c.params.environment.gravity_m_s2;
  const double s0 = kPi<double> * c.params.canopy.nominal_diameter_m *
                    c.params.canopy.nominal_diameter_m / 4,
               d0 = c.params.canopy.nominal_diameter_m;
  // Canopy.
  const Vector3<double> vc = Vector3<double>(U, V, W) - w_b;
  const double sc = std::hypot(vc.x(), vc.y());
  const double alpha = std::atan2(sc, vc.z());
  const double qc = rho / 2 * vc.squaredNorm();
  const Vector3<double> e_lat(vc.x() / sc, vc.y() / sc, 0), e_z(0, 0, 1);
  const Coefficients k = by_hand(c, alpha);
  const Vector3<double> Fc = -qc * s0 * (k.cn * e_lat + k.ct * e_z);
  const Vector3<double> Mc = qc * s0 * d0 * k.cm * e_lat.cross(e_z);
  // Payload.
  const Vector3<double> vp = Vector3<double>(U + Q * l, V - P * l, W) - w_b;  // steady wind: same
  const Vector3<double> Fp = -(rho / 2) * vp.norm() * vp * c.params.payload.drag_coefficient *
                             c.params.payload.reference_area_m2;
  const Vector3<double> Mp(-l * Fp.y(), l * Fp.x(), 0);
  // Weight.
  const Vector3<double> gb = g * Vector3<double>(-st, sf * ct, cf * ct);
  const double m = c.params.canopy.mass_kg + c.params.payload.mass_kg,
               a3 = c.params.payload.mass_kg * l;
  const Vector3<double> Fg = m * gb, Mg(-a3 * gb.y(), a3 * gb.x(), 0);

  const Vector3<double> F = Fg + Fc + Fp, M = Mg + Mc + Mp;
  const double tol_f = is_float<S> ? 2e-3 : 1e-9;  // N, on forces of ~1e3 N
  const double tol_m = is_float<S> ? 2e-2 : 1e-8;  // N m, on moments of ~1e4 N m
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(d(diag.force_body_n(i)), F(i), tol_f) << "force " << i;
    EXPECT_NEAR(d(diag.moment_body_n_m(i)), M(i), tol_m) << "moment " << i;
  }
  EXPECT_NEAR(d(diag.alpha_c_rad), alpha, is_float<S> ? 1e-6 : 1e-13);
  EXPECT_NEAR(d(diag.airspeed_c_m_s()), vc.norm(), is_float<S> ? 1e-5 : 1e-12);
  EXPECT_NEAR(d(diag.airspeed_p_m_s()), vp.norm(), is_float<S> ? 1e-5 : 1e-12);

  // Kinematics, eq. (3a-3f).
  const double tol_k = is_float<S> ? 1e-5 : 1e-13;
  EXPECT_NEAR(d(f(state::theta)), Q * cf - R * sf, tol_k);
  EXPECT_NEAR(d(f(state::phi)), P + Q * sf * std::tan(th) + R * cf * std::tan(th), tol_k);
  EXPECT_NEAR(d(f(state::psi)), (Q * sf + R * cf) / ct, tol_k);
  const Vector3<double> xdot = ceb * Vector3<double>(U, V, W);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(d(f(state::x1 + i)), xdot(i), 10 * tol_k) << i;
}

TYPED_TEST(ForcesTest, WindAtThePayloadIsTakenAtThePayloadsPosition) {
  using S = TypeParam;
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Model<S> model;
  ASSERT_EQ(model.init(ref.params, ref.table), Status::ok);
  // Wind only below z1 = 2 m: the canopy centroid at z1 = 0 is in still air,
  // the payload 4.5 m below it is in a 5 m/s wind along x1.
  struct Layer {
    Vector3<S> operator()(S, const Vector3<S>& x) const {
      return x.z() > S(2) ? Vector3<S>(S(5), S(0), S(0)) : Vector3<S>::Zero();
    }
  };
  StateVector<S> y = StateVector<S>::Zero();
  y(state::w) = S(7);
  StateVector<S> f;
  Diagnostics<S> diag;
  ASSERT_EQ(model.derivatives(S(0), y, Layer{}, f, diag) & step_flag::error_mask, 0u);
  EXPECT_EQ(d(diag.alpha_c_rad), 0.0);  // the canopy sees no wind
  EXPECT_NEAR(d(diag.airspeed_p_m_s()), std::hypot(5.0, 7.0), 1e-5);
  EXPECT_NEAR(d(diag.alpha_p_rad()), std::atan2(5.0, 7.0), 1e-6);
  // The air pushes the payload along +x (its drag opposes its velocity
  // relative to the air, which is -5 m/s along x); that force at (0, 0, l)
  // has the moment l F_x > 0 about y.
  EXPECT_GT(d(diag.force_body_n.x()), 0.0);
  EXPECT_GT(d(diag.moment_body_n_m.y()), 0.0);
}

TYPED_TEST(ForcesTest, PositivePitchingMomentIncreasesIncidence) {
  using S = TypeParam;
  // MODEL.md: positive CM increases alpha (destabilising), negative restores.
  // A canopy with no force, only a constant moment coefficient, in vacuum
  // otherwise (no weight, no payload drag).
  for (double cm : {0.05, -0.05}) {
    Parameters<S> p = plain_parameters<S>();
    p.environment.gravity_m_s2 = 0;
    p.payload.drag_coefficient = 0;
    AeroTableData<S> t;
    EXPECT_EQ(t.add_point(S(0), S(0), S(0), static_cast<S>(cm)), Status::ok);
    EXPECT_EQ(t.add_point(kPi<S> / 2, S(0), S(0), static_cast<S>(cm)), Status::ok);
    p.canopy.apex_to_centroid_m = 0;  // CM about C = CM about the apex
    InitialState<S> x0;
    x0.w_m_s = S(10);
    x0.u_m_s = S(0.5);  // alpha about 2.9 deg
    Simulator<S> sim;
    ASSERT_EQ(sim.init(p, t, x0, S(0.01)), Status::ok);
    const double alpha0 = d(sim.outputs().air.alpha_c_rad);
    for (int i = 0; i < 50; ++i)
      ASSERT_TRUE(sim.step().ok());
    const double alpha1 = d(sim.outputs().air.alpha_c_rad);
    if (cm > 0) {
      EXPECT_GT(alpha1, alpha0 + 0.01) << "destabilising";
    } else {
      EXPECT_LT(alpha1, alpha0 - 0.01) << "restoring";
    }
  }
}

}  // namespace
}  // namespace chutedyn::test
