// The right-hand side of the 12 equations: the paper's PARA, with AIR
// (air-relative velocities and incidences), FORCES (canopy, payload,
// weight) and the kinematics, exactly as MODEL.md sections 1 to 4.
#ifndef CHUTEDYN_DYNAMICS_HPP
#define CHUTEDYN_DYNAMICS_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "chutedyn/aero/grid.hpp"
#include "chutedyn/aero/table.hpp"
#include "chutedyn/aero/table_lookup.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/detail/fused.hpp"
#include "chutedyn/detail/numerics.hpp"
#include "chutedyn/math/quaternion.hpp"
#include "chutedyn/math/rotation.hpp"
#include "chutedyn/math/trig.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/math/units.hpp"
#include "chutedyn/model/mass_properties.hpp"
#include "chutedyn/model/parameters.hpp"
#include "chutedyn/model/state.hpp"
#include "chutedyn/wind/source.hpp"
#include "chutedyn/wind/steady.hpp"

namespace chutedyn {

// What one evaluation found, besides the derivatives. Only what the
// evaluation needs anyway is stored; speeds and the payload's incidence are
// derived on request, so no evaluation pays for outputs nobody reads.
template <typename Scalar>
struct Diagnostics {
  Scalar alpha_c_rad = 0;  // incidence at the canopy, [0, pi]
  Scalar cos_theta = 1;    // cos of the Euler pitch angle (Euler form; the quaternion form,
                           // which has no singularity to watch, leaves it at 1)
  Vector3<Scalar> air_velocity_c_body_m_s = Vector3<Scalar>::Zero();  // C relative to the air
  Vector3<Scalar> air_velocity_p_body_m_s = Vector3<Scalar>::Zero();  // payload, ditto
  Vector3<Scalar> force_body_n = Vector3<Scalar>::Zero();             // (X, Y, Z)
  Vector3<Scalar> moment_body_n_m = Vector3<Scalar>::Zero();          // (L, M, N) about C

  Scalar airspeed_c_m_s() const { return air_velocity_c_body_m_s.norm(); }
  Scalar airspeed_p_m_s() const { return air_velocity_p_body_m_s.norm(); }
  // Incidence at the payload, [0, pi], defined as at the canopy.
  Scalar alpha_p_rad() const {
    const Vector3<Scalar>& v = air_velocity_p_body_m_s;
    return trig::incidence(std::sqrt(v.x() * v.x() + v.y() * v.y()), v.z());
  }
};

template <typename Scalar>
class Model {
 public:
  // Validates the parameters and the table, computes the mass properties,
  // factors the mass matrix and converts the table (INITL). Nothing of this
  // is repeated per step.
  Status init(const Parameters<Scalar>& params, const AeroTableData<Scalar>& table) {
    initialised_ = false;
    Status s = init_common(params);
    if (s != Status::ok) return s;
    const auto& c = params.canopy;
    s = aero_.build(table, c.apex_to_centroid_m / c.nominal_diameter_m);
    if (s != Status::ok) return s;
    grid_ = AeroGridLookup<Scalar>{};
    two_angle_ = false;
    initialised_ = true;
    return Status::ok;
  }

  // The same with aerodynamic data over two angles (aero_grid.hpp): a view
  // of the caller's arrays, which must outlive the model and not change.
  Status init(const Parameters<Scalar>& params, const AeroGrid<Scalar>& grid) {
    initialised_ = false;
    Status s = init_common(params);
    if (s != Status::ok) return s;
    const auto& c = params.canopy;
    s = grid_.build(grid, c.apex_to_centroid_m / c.nominal_diameter_m);
    if (s != Status::ok) return s;
    aero_ = AeroCoefficients<Scalar>{};
    two_angle_ = true;
    initialised_ = true;
    return Status::ok;
  }

  // Kirchhoff's equations need the rate of change of the wind along the
  // canopy's path, taken as the central difference over +-interval/2
  // (lib/docs/kirchhoff.md): Simulator::init sets it to the step, so the
  // evaluations' windows tile the time axis and a wind jump's impulse
  // is kept whole. Ignored by the paper's equations. step_size_invalid
  // (nothing changed) unless finite and > 0.
  Status set_wind_rate_interval(Scalar interval_s) {
    if (!(std::isfinite(interval_s) && interval_s > Scalar(0))) return Status::step_size_invalid;
    wind_rate_half_interval_s_ = interval_s / Scalar(2);
    return Status::ok;
  }

  bool initialised() const { return initialised_; }
  const Parameters<Scalar>& parameters() const { return params_; }
  const MassProperties<Scalar>& mass_properties() const { return mass_; }
  // The single-angle table's coefficients (empty with a grid), and the grid.
  const AeroCoefficients<Scalar>& aero() const { return aero_; }
  const AeroGridLookup<Scalar>& aero_grid() const { return grid_; }
  bool two_angle_table() const { return two_angle_; }
  // The canopy's drag coefficient in axial flow (alpha = 0), either table.
  Scalar axial_drag_coefficient() const {
    return two_angle_ ? -grid_.grid().at(0, 0).cz : aero_.ct(0);
  }

  // dy/dt at (t, y) with the given wind source. Returns step_flag bits; on
  // an error bit the derivatives are not meaningful (but are finite unless
  // the state itself was not). check_finite = false leaves out the final
  // test of the derivatives for non-finite values (state_not_finite), for a
  // caller that tests what it computes from them (Abm4Stepper). The paper's state (StateVector,
  // Euler angles), or the quaternion form's (QuaternionStateVector, quaternion.hpp): the same
  // equations with the attitude as a quaternion.
  template <class Wind, int N>
  std::uint32_t derivatives(Scalar t_s, const Eigen::Matrix<Scalar, N, 1>& y, const Wind& wind,
                            Eigen::Matrix<Scalar, N, 1>& dydt, Diagnostics<Scalar>& diag,
                            bool check_finite = true) const;
  // The paper's state given as any Eigen expression (a Map over the
  // caller's array, say): evaluated into a StateVector first.
  template <class Wind, class Derived>
  std::uint32_t derivatives(Scalar t_s, const Eigen::MatrixBase<Derived>& y, const Wind& wind,
                            StateVector<Scalar>& dydt, Diagnostics<Scalar>& diag) const {
    const StateVector<Scalar> state = y;
    return derivatives(t_s, state, wind, dydt, diag);
  }

 private:
  // The parameters' part of init (everything but the aerodynamic data).
  Status init_common(const Parameters<Scalar>& params) {
    Status s = params.validate();
    if (s != Status::ok) return s;
    // The mass matrix's included and apparent air: with the standard
    // atmosphere, at the origin's density, held constant through the drop
    // (lib/docs/atmosphere.md says why and what that leaves out).
    Parameters<Scalar> for_mass = params;
    if (params.environment.atmosphere == AtmosphereModel::us1976)
      for_mass.environment.air_density_kg_m3 =
          Us1976Atmosphere<Scalar>::at(params.environment.origin_altitude_msl_m).density_kg_m3;
    s = mass_.compute(for_mass);
    if (s != Status::ok) return s;
    const auto& c = params.canopy;
    params_ = params;
    const Scalar rho = params.environment.air_density_kg_m3;
    const Scalar s0 = kPi<Scalar> * c.nominal_diameter_m * c.nominal_diameter_m / Scalar(4);
    half_rho_s0_ = rho * s0 / Scalar(2);
    d0_ = c.nominal_diameter_m;
    half_rho_cdp_sp_ =
        rho * params.payload.drag_coefficient * params.payload.reference_area_m2 / Scalar(2);
    half_s0_ = s0 / Scalar(2);
    half_cdp_sp_ = params.payload.drag_coefficient * params.payload.reference_area_m2 / Scalar(2);
    standard_atmosphere_ = params.environment.atmosphere == AtmosphereModel::us1976;
    kirchhoff_ = params.equations_of_motion == EquationsOfMotion::kirchhoff;
    munk_in_equations_ = !params.table_includes_munk_moment;
    origin_altitude_msl_m_ = params.environment.origin_altitude_msl_m;
    l_ = params.payload.distance_m;
    g_ = params.environment.gravity_m_s2;
    return Status::ok;
  }

  // What every evaluation reads first, the table (most of the object) last.
  Scalar half_rho_s0_ = 0;      // rho S0 / 2
  Scalar d0_ = 0;               // reference length D0
  Scalar half_rho_cdp_sp_ = 0;  // rho CDp Sp / 2
  Scalar l_ = 0;                // payload distance
  Scalar g_ = 0;
  bool initialised_ = false;
  MassProperties<Scalar> mass_{};
  AeroCoefficients<Scalar> aero_{};
  Parameters<Scalar> params_{};
  // The standard atmosphere's (the offsets of the members above stay
  // within one load's reach on the Cortex-M).
  bool standard_atmosphere_ = false;  // us1976: the densities per evaluation
  bool kirchhoff_ = false;            // EquationsOfMotion::kirchhoff
  bool munk_in_equations_ = true;     // kirchhoff: the Munk moment is not in the table
  Scalar wind_rate_half_interval_s_ = Scalar(0.005);
  Scalar origin_altitude_msl_m_ = 0;
  Scalar half_s0_ = 0;      // S0 / 2
  Scalar half_cdp_sp_ = 0;  // CDp Sp / 2
  bool two_angle_ = false;  // the grid, not aero_, gives the coefficients
  AeroGridLookup<Scalar> grid_{};
};

template <typename Scalar>
template <class Wind, int N>
std::uint32_t Model<Scalar>::derivatives(Scalar t_s, const Eigen::Matrix<Scalar, N, 1>& y,
                                         const Wind& wind, Eigen::Matrix<Scalar, N, 1>& dydt,
                                         Diagnostics<Scalar>& diag, bool check_finite) const {
  static_assert(N == kStateSize || N == kQuaternionStateSize,
                "the state is StateVector or QuaternionStateVector");
  constexpr bool quaternion = N == kQuaternionStateSize;
  constexpr int ix = quaternion ? qstate::x1 : state::x1;  // position's index
  using Num = Numerics<Scalar>;
  const Scalar zero(0), one(1);
  std::uint32_t flags = 0;

  // Inputs below the flush limit are read as zero where that is needed
  // (see numerics.hpp).
  const Scalar U = Num::input(y(state::u)), V = Num::input(y(state::v)),
               W = Num::input(y(state::w));
  const Scalar P = Num::input(y(state::p)), Q = Num::input(y(state::q)),
               R = Num::input(y(state::r));
  // Euler form: the angles' sines and cosines, computed once and shared.
  const EulerTrig<Scalar> e = [&] {
    if constexpr (quaternion) {
      return EulerTrig<Scalar>{};  // not used
    } else {
      return EulerTrig<Scalar>::from_angles(Num::input(y(state::theta)), Num::input(y(state::phi)),
                                            Num::input(y(state::psi)));
    }
  }();

  // Singularity of eq. (3a-3c): flagged, and the divisor kept finite so the
  // rejected step produces no NaN. (The quaternion form has none.)
  const bool singular = !quaternion && !(std::abs(e.ct) >= Num::euler_cos_limit);
  flags |= singular ? step_flag::euler_singularity : 0u;
  const Scalar ct_safe = singular ? std::copysign(Num::euler_cos_limit, e.ct) : e.ct;
  const Scalar inv_ct = one / ct_safe;

  // C_eb by its entries, as scalars: each is used once or twice, and a 3x3
  // temporary would go through memory. The sums of products here and below
  // are mul_add (fused.hpp): fused where the target fuses, otherwise the
  // same operations in the same order as written out.
  Scalar qc[9] = {};  // the quaternion form's (unused, and removed, in the Euler form's)
  if constexpr (quaternion)
    quaternion_to_dcm(y(qstate::q0), y(qstate::q0 + 1), y(qstate::q0 + 2), y(qstate::q0 + 3), qc);
  const Scalar sfst = e.sf * e.st, cfst = e.cf * e.st;
  const Scalar c00 = quaternion ? qc[0] : e.ct * e.cp;
  const Scalar c01 = quaternion ? qc[1] : mul_add(sfst, e.cp, -(e.cf * e.sp));
  const Scalar c02 = quaternion ? qc[2] : mul_add(cfst, e.cp, e.sf * e.sp);
  const Scalar c10 = quaternion ? qc[3] : e.ct * e.sp;
  const Scalar c11 = quaternion ? qc[4] : mul_add(sfst, e.sp, e.cf * e.cp);
  const Scalar c12 = quaternion ? qc[5] : mul_add(cfst, e.sp, -(e.sf * e.cp));
  const Scalar c20 = quaternion ? qc[6] : -e.st;
  const Scalar c21 = quaternion ? qc[7] : e.sf * e.ct;
  const Scalar c22 = quaternion ? qc[8] : e.cf * e.ct;

  // AIR: velocities relative to the air at the canopy centroid and at the
  // payload (0, 0, l). Still air (a type known at compile time) has no
  // wind to evaluate or rotate.
  Vector3<Scalar> rel_c(U, V, W);
  Vector3<Scalar> rel_p(U + Q * l_, V - P * l_, W);
  // C's Earth velocity C_eb (U, V, W): eq. (3d-3f), and Kirchhoff's path.
  const auto earth_velocity = [&] {
    return Vector3<Scalar>(mul_add(c02, W, mul_add(c01, V, c00 * U)),
                           mul_add(c12, W, mul_add(c11, V, c10 * U)),
                           mul_add(c22, W, mul_add(c21, V, c20 * U)));
  };
  // Kirchhoff only: d(wind in body axes)/dt along the canopy's path.
  Vector3<Scalar> wind_rate_body = Vector3<Scalar>::Zero();
  if constexpr (!std::is_same_v<Wind, StillAir<Scalar>>) {
    const Vector3<Scalar> pos_c(y(ix), y(ix + 1), y(ix + 2));
    const Vector3<Scalar> pos_p = pos_c + l_ * Vector3<Scalar>(c02, c12, c22);
    Vector3<Scalar> wind_c = wind_at(wind, t_s, pos_c, flags);
    Vector3<Scalar> wind_p = wind_at(wind, t_s, pos_p, flags);
    const bool wind_bad = !std::isfinite(wind_c.sum() + wind_p.sum());
    if (wind_bad) {  // rejected step; keep the arithmetic finite
      flags |= step_flag::wind_not_finite;
      wind_c.setZero();
      wind_p.setZero();
    }
    // Minus C_eb^T times the wind, each in body axes.
    const auto to_body = [&](const Vector3<Scalar>& w) {
      return Vector3<Scalar>(mul_add(c20, w.z(), mul_add(c10, w.y(), c00 * w.x())),
                             mul_add(c21, w.z(), mul_add(c11, w.y(), c01 * w.x())),
                             mul_add(c22, w.z(), mul_add(c12, w.y(), c02 * w.x())));
    };
    const Vector3<Scalar> wind_c_body = to_body(wind_c);
    rel_c -= wind_c_body;
    rel_p -= to_body(wind_p);
    if (kirchhoff_) {
      // C_be dw/dt - omega x w_b, dw/dt by a central difference along the
      // canopy's Earth velocity (lib/docs/kirchhoff.md).
      const Scalar dt = wind_rate_half_interval_s_;
      const Vector3<Scalar> path = dt * earth_velocity();
      const Vector3<Scalar> ahead = wind_at(wind, t_s + dt, Vector3<Scalar>(pos_c + path), flags);
      const Vector3<Scalar> behind = wind_at(wind, t_s - dt, Vector3<Scalar>(pos_c - path), flags);
      Vector3<Scalar> rate_earth = (ahead - behind) / (dt + dt);
      if (!std::isfinite(rate_earth.sum())) {
        flags |= step_flag::wind_not_finite;
        rate_earth.setZero();
      }
      const Vector3<Scalar>& wb = wind_c_body;
      wind_rate_body =
          to_body(rate_earth) - Vector3<Scalar>(Q * wb.z() - R * wb.y(), R * wb.x() - P * wb.z(),
                                                P * wb.y() - Q * wb.x());
    }
  } else {
    (void)t_s;
    (void)wind;
  }

  // Density: the paper's constant, or the standard atmosphere's at the
  // canopy's and at the payload's altitude (atmosphere.hpp).
  Scalar half_rho_s0 = half_rho_s0_, half_rho_cdp_sp = half_rho_cdp_sp_;
  // The choice is fixed at init: the branch goes the same way every time.
  // (Its presence costs the constant density's evaluation 14 instructions
  // on the Cortex-M4F; out-of-line variants measured no better.)
  if (standard_atmosphere_) {
    const Scalar z_c = y(ix + 2);
    const AtmosphereSample<Scalar> at_c =
        Us1976Atmosphere<Scalar>::at(origin_altitude_msl_m_ - z_c);
    const AtmosphereSample<Scalar> at_p =
        Us1976Atmosphere<Scalar>::at(origin_altitude_msl_m_ - (z_c + l_ * c22));
    flags |= (at_c.inside && at_p.inside) ? 0u : step_flag::altitude_outside_atmosphere;
    half_rho_s0 = at_c.density_kg_m3 * half_s0_;
    half_rho_cdp_sp = at_p.density_kg_m3 * half_cdp_sp_;
  }

  // Canopy: incidence, lateral direction, coefficients.
  const Scalar lateral2_c = mul_add(rel_c.x(), rel_c.x(), rel_c.y() * rel_c.y());
  const Scalar lateral_c = std::sqrt(lateral2_c);
  const Scalar speed2_c = mul_add(rel_c.z(), rel_c.z(), lateral2_c);
  const Scalar alpha_c = trig::incidence(lateral_c, rel_c.z());
  const Scalar qs = half_rho_s0 * speed2_c;  // q_c S0
  Vector3<Scalar> f_canopy, m_canopy;
  // The choice is fixed at init: the branch goes the same way every time.
  // (It costs the single-angle table's evaluation 10 instructions on the
  // Cortex-M4F; computing that path always and replacing its result by an
  // out-of-line grid lookup measured 18.)
  if (two_angle_) {
    const AeroGridSample<Scalar> coef = grid_.lookup(alpha_c, rel_c.x(), rel_c.y());
    flags |= coef.beyond_table ? step_flag::table_range_left : 0u;
    f_canopy = qs * coef.force;
    m_canopy = (qs * d0_) * coef.moment;
  } else {
    // e_lat = (u_c, v_c) / s_c; with s_c = 0 it is taken as zero, so the
    // force is axial and the moment zero (MODEL.md section 4).
    const Scalar inv_lateral_c = lateral_c > zero ? one / lateral_c : zero;
    const Scalar ex = rel_c.x() * inv_lateral_c, ey = rel_c.y() * inv_lateral_c;
    const AeroSample<Scalar> coef = aero_.lookup(alpha_c);
    flags |= coef.beyond_table ? step_flag::table_range_left : 0u;
    f_canopy = Vector3<Scalar>(-qs * coef.cn * ex, -qs * coef.cn * ey, -qs * coef.ct);
    const Scalar qsd_cm = qs * d0_ * coef.cm;
    m_canopy = Vector3<Scalar>(qsd_cm * ey, -qsd_cm * ex, zero);  // e_lat x e_z
  }

  // Payload: drag only, at (0, 0, l).
  const Scalar speed_p = std::sqrt(
      mul_add(rel_p.z(), rel_p.z(), mul_add(rel_p.y(), rel_p.y(), rel_p.x() * rel_p.x())));
  const Vector3<Scalar> f_payload = (-half_rho_cdp_sp * speed_p) * rel_p;
  const Vector3<Scalar> m_payload(-l_ * f_payload.y(), l_ * f_payload.x(), zero);

  // Weight at the mass centre of canopy and payload.
  const Scalar m = mass_.body_mass_kg, a3 = mass_.A3;
  // g C_eb^T (0, 0, 1): C_eb's last row, in either attitude form.
  const Vector3<Scalar> g_b(g_ * c20, g_ * c21, g_ * c22);
  const Vector3<Scalar> m_weight(-a3 * g_b.y(), a3 * g_b.x(), zero);

  const Vector3<Scalar> force(mul_add(m, g_b.x(), f_canopy.x()) + f_payload.x(),
                              mul_add(m, g_b.y(), f_canopy.y()) + f_payload.y(),
                              mul_add(m, g_b.z(), f_canopy.z()) + f_payload.z());
  const Vector3<Scalar> moment = m_weight + m_canopy + m_payload;

  // Eq. (1): force = mass_matrix * acceleration + velocity products.
  const Scalar M1 = mass_.M1, M2 = mass_.M2, M3 = mass_.M3;
  const Scalar i2_i3 = mass_.I2_minus_I3, i1_i3 = mass_.I1_minus_I3, i2_i1 = mass_.I2_minus_I1;
  const Scalar cross_u = mul_add(Q, W, -R * V);  // (dU - R V + Q W) without dU
  const Scalar cross_v = mul_add(R, U, -P * W);
  const Scalar cross_w = mul_add(P, V, -Q * U);
  Scalar rx, ry, rz, rl, rm, rn;
  // The choice is fixed at init: the branch goes the same way every time.
  if (!kirchhoff_) {
    rx = force.x() - mul_add(M1, cross_u, R * P * a3);
    ry = force.y() - mul_add(M2, cross_v, R * Q * a3);
    rz = force.z() - mul_add(M3, cross_w, -(mul_add(P, P, Q * Q) * a3));
    rl = moment.x() - mul_add(-cross_v, a3, -(i2_i3 * Q * R));
    rm = moment.y() - mul_add(cross_u, a3, i1_i3 * R * P);
    rn = moment.z() - (i2_i1 * P * Q);
  } else {
    // Kirchhoff (lib/docs/kirchhoff.md): the solid mass m with inertial
    // velocities; the air's (1 + k_i) m_e with the air-relative velocity
    // v_r: its momentum's rate ma_i (dv_r/dt)_i + (omega x ma v_r)_i, and
    // the moment v_r x (ma v_r), the Munk moment. The inertias' products
    // are the paper's (the air rotates with the body). Same mass matrix.
    const Scalar ma1 = mass_.air_mass1_kg, ma2 = mass_.air_mass2_kg, ma3 = mass_.air_mass3_kg;
    const Scalar ur = rel_c.x(), vr = rel_c.y(), wr = rel_c.z();
    const Scalar pu = ma1 * ur, pv = ma2 * vr, pw = ma3 * wr;  // the air's momentum
    rx = force.x() - (m * cross_u + R * P * a3 + ((Q * pw - R * pv) - ma1 * wind_rate_body.x()));
    ry = force.y() - (m * cross_v + R * Q * a3 + ((R * pu - P * pw) - ma2 * wind_rate_body.y()));
    rz = force.z() -
         (m * cross_w - (P * P + Q * Q) * a3 + ((P * pv - Q * pu) - ma3 * wind_rate_body.z()));
    rl = moment.x() - (-cross_v * a3 - i2_i3 * Q * R);
    rm = moment.y() - (cross_u * a3 + i1_i3 * R * P);
    rn = moment.z() - (i2_i1 * P * Q);
    if (munk_in_equations_) {
      rl -= vr * pw - wr * pv;
      rm -= wr * pu - ur * pw;
      rn -= ur * pv - vr * pu;
    }
  }
  // The inverse mass matrix's product, by its blocks (mass_properties.hpp).
  const auto& inv = mass_.inverse;
  dydt(state::u) = mul_add(inv.uq, rm, inv.uu * rx);
  dydt(state::v) = mul_add(inv.vp, rl, inv.vv * ry);
  dydt(state::w) = inv.ww * rz;
  dydt(state::p) = mul_add(inv.pp, rl, inv.pv * ry);
  dydt(state::q) = mul_add(inv.qq, rm, inv.qu * rx);
  dydt(state::r) = inv.rr * rn;

  // Eq. (3a-3c), or the quaternion's rates, and (3d-3f).
  if constexpr (!quaternion) {
    const Scalar q_sf_r_cf = mul_add(R, e.cf, Q * e.sf);
    dydt(state::theta) = mul_add(Q, e.cf, -(R * e.sf));
    dydt(state::phi) = mul_add(q_sf_r_cf * e.st, inv_ct, P);
    dydt(state::psi) = q_sf_r_cf * inv_ct;
    diag.cos_theta = e.ct;
  } else {
    Scalar rates[4];
    quaternion_rates(y(qstate::q0), y(qstate::q0 + 1), y(qstate::q0 + 2), y(qstate::q0 + 3), P, Q,
                     R, rates);
    for (int i = 0; i < 4; ++i)
      dydt(qstate::q0 + i) = rates[i];
  }
  const Vector3<Scalar> position_rate = earth_velocity();
  dydt(ix) = position_rate.x();
  dydt(ix + 1) = position_rate.y();
  dydt(ix + 2) = position_rate.z();

  if (check_finite) flags |= std::isfinite(dydt.sum()) ? 0u : step_flag::state_not_finite;

  diag.alpha_c_rad = alpha_c;
  diag.air_velocity_c_body_m_s = rel_c;
  diag.air_velocity_p_body_m_s = rel_p;
  diag.force_body_n = force;
  diag.moment_body_n_m = moment;
  return flags;
}

}  // namespace chutedyn

#endif  // CHUTEDYN_DYNAMICS_HPP
