// The equations-of-motion stage: from the loads to the accelerations
// (dU, dV, dW, dP, dQ, dR), as a compile-time policy of the model
// (model/options.hpp):
//   PaperEquations       the paper's eq. (1) (MODEL.md section 3): a constant
//                        mass matrix, each velocity product with its own
//                        axis's effective mass, inertial velocities
//   KirchhoffEquations   Kirchhoff's equations with the apparent-mass tensor
//                        (lib/docs/kirchhoff.md): the air's (1 + k_i) m_e
//                        carries the air-relative momentum (the Munk moment,
//                        the air's acceleration in a gust)
//   SelectableEquations  either, as Parameters::equations_of_motion says at
//                        init (a run-time branch per evaluation)
// Both solve the same mass matrix, inverted once at init by its blocks
// (MassProperties::inverse).
#ifndef CHUTEDYN_MODEL_EQUATIONS_OF_MOTION_HPP
#define CHUTEDYN_MODEL_EQUATIONS_OF_MOTION_HPP

#include "chutedyn/core/state.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/detail/fused.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/model/air_data.hpp"
#include "chutedyn/model/kinematics.hpp"
#include "chutedyn/model/mass_properties.hpp"
#include "chutedyn/model/parameters.hpp"

namespace chutedyn {

namespace detail {
// The parts of eq. (1) both forms share: the translational velocity
// products without the accelerations, (dU - R V + Q W) - dU and so on.
template <typename Scalar>
struct VelocityProducts {
  Scalar u, v, w;
  explicit VelocityProducts(const BodyFrame<Scalar>& f)
      : u(mul_add(f.Q, f.W, -f.R * f.V)),
        v(mul_add(f.R, f.U, -f.P * f.W)),
        w(mul_add(f.P, f.V, -f.Q * f.U)) {}
};

// The accelerations from the residuals (force minus velocity products),
// by the mass matrix's inverse blocks: U with Q, V with P, W and R alone.
template <typename Scalar, class Vector>
void solve_accelerations(const typename MassProperties<Scalar>::InverseBlocks& inv, Scalar rx,
                         Scalar ry, Scalar rz, Scalar rl, Scalar rm, Scalar rn, Vector& dydt) {
  dydt(state::u) = mul_add(inv.uq, rm, inv.uu * rx);
  dydt(state::v) = mul_add(inv.vp, rl, inv.vv * ry);
  dydt(state::w) = inv.ww * rz;
  dydt(state::p) = mul_add(inv.pp, rl, inv.pv * ry);
  dydt(state::q) = mul_add(inv.qq, rm, inv.qu * rx);
  dydt(state::r) = inv.rr * rn;
}
}  // namespace detail

template <typename Scalar>
class PaperEquations {
 public:
  static constexpr bool kMayNeedWindRate = false;

  Status init(const Parameters<Scalar>& p, const MassProperties<Scalar>& m) {
    if (p.equations_of_motion != EquationsOfMotion::paper)
      return Status::equations_of_motion_not_in_model;
    M1_ = m.M1;
    M2_ = m.M2;
    M3_ = m.M3;
    a3_ = m.A3;
    i2_i3_ = m.I2_minus_I3;
    i1_i3_ = m.I1_minus_I3;
    i2_i1_ = m.I2_minus_I1;
    inv_ = m.inverse;
    return Status::ok;
  }
  bool needs_wind_rate() const { return false; }

  // X = M1 (dU - R V + Q W) + (R P + dQ) A3, ... (MODEL.md section 3),
  // solved for the accelerations; force and moment are the sum of the loads.
  template <class Vector>
  void accelerations(const BodyFrame<Scalar>& f, const AirData<Scalar>& /*air*/,
                     const Vector3<Scalar>& force, const Vector3<Scalar>& moment,
                     Vector& dydt) const {
    const Scalar P = f.P, Q = f.Q, R = f.R, a3 = a3_;
    const detail::VelocityProducts<Scalar> cross(f);
    const Scalar rx = force.x() - mul_add(M1_, cross.u, R * P * a3);
    const Scalar ry = force.y() - mul_add(M2_, cross.v, R * Q * a3);
    const Scalar rz = force.z() - mul_add(M3_, cross.w, -(mul_add(P, P, Q * Q) * a3));
    const Scalar rl = moment.x() - mul_add(-cross.v, a3, -(i2_i3_ * Q * R));
    const Scalar rm = moment.y() - mul_add(cross.u, a3, i1_i3_ * R * P);
    const Scalar rn = moment.z() - (i2_i1_ * P * Q);
    detail::solve_accelerations<Scalar>(inv_, rx, ry, rz, rl, rm, rn, dydt);
  }

 private:
  Scalar M1_ = 0, M2_ = 0, M3_ = 0, a3_ = 0;
  Scalar i2_i3_ = 0, i1_i3_ = 0, i2_i1_ = 0;
  typename MassProperties<Scalar>::InverseBlocks inv_{};
};

template <typename Scalar>
class KirchhoffEquations {
 public:
  static constexpr bool kMayNeedWindRate = true;

  Status init(const Parameters<Scalar>& p, const MassProperties<Scalar>& m) {
    if (p.equations_of_motion != EquationsOfMotion::kirchhoff)
      return Status::equations_of_motion_not_in_model;
    m_ = m.body_mass_kg;
    a3_ = m.A3;
    ma1_ = m.air_mass1_kg;
    ma2_ = m.air_mass2_kg;
    ma3_ = m.air_mass3_kg;
    i2_i3_ = m.I2_minus_I3;
    i1_i3_ = m.I1_minus_I3;
    i2_i1_ = m.I2_minus_I1;
    munk_in_equations_ = !p.table_includes_munk_moment;
    inv_ = m.inverse;
    return Status::ok;
  }
  bool needs_wind_rate() const { return true; }

  // The solid mass m with inertial velocities; the air's (1 + k_i) m_e with
  // the air-relative velocity v_r: its momentum's rate ma_i (dv_r/dt)_i +
  // (omega x ma v_r)_i, and the moment v_r x (ma v_r), the Munk moment
  // (left out when the table already holds it). The inertias' products are
  // the paper's (the air rotates with the body). The same mass matrix.
  template <class Vector>
  void accelerations(const BodyFrame<Scalar>& f, const AirData<Scalar>& air,
                     const Vector3<Scalar>& force, const Vector3<Scalar>& moment,
                     Vector& dydt) const {
    const Scalar P = f.P, Q = f.Q, R = f.R, a3 = a3_, m = m_;
    const detail::VelocityProducts<Scalar> cross(f);
    const Vector3<Scalar>& rate = air.wind_rate_body;
    const Scalar ur = air.rel_c.x(), vr = air.rel_c.y(), wr = air.rel_c.z();
    const Scalar pu = ma1_ * ur, pv = ma2_ * vr, pw = ma3_ * wr;  // the air's momentum
    const Scalar rx =
        force.x() - (m * cross.u + R * P * a3 + ((Q * pw - R * pv) - ma1_ * rate.x()));
    const Scalar ry =
        force.y() - (m * cross.v + R * Q * a3 + ((R * pu - P * pw) - ma2_ * rate.y()));
    const Scalar rz =
        force.z() - (m * cross.w - (P * P + Q * Q) * a3 + ((P * pv - Q * pu) - ma3_ * rate.z()));
    Scalar rl = moment.x() - (-cross.v * a3 - i2_i3_ * Q * R);
    Scalar rm = moment.y() - (cross.u * a3 + i1_i3_ * R * P);
    Scalar rn = moment.z() - (i2_i1_ * P * Q);
    if (munk_in_equations_) {
      rl -= vr * pw - wr * pv;
      rm -= wr * pu - ur * pw;
      rn -= ur * pv - vr * pu;
    }
    detail::solve_accelerations<Scalar>(inv_, rx, ry, rz, rl, rm, rn, dydt);
  }

 private:
  Scalar m_ = 0, a3_ = 0, ma1_ = 0, ma2_ = 0, ma3_ = 0;
  Scalar i2_i3_ = 0, i1_i3_ = 0, i2_i1_ = 0;
  bool munk_in_equations_ = true;
  typename MassProperties<Scalar>::InverseBlocks inv_{};
};

template <typename Scalar>
class SelectableEquations {
 public:
  static constexpr bool kMayNeedWindRate = true;

  Status init(const Parameters<Scalar>& p, const MassProperties<Scalar>& m) {
    kirchhoff_ = p.equations_of_motion == EquationsOfMotion::kirchhoff;
    return kirchhoff_ ? kirchhoff_equations_.init(p, m) : paper_.init(p, m);
  }
  bool needs_wind_rate() const { return kirchhoff_; }

  template <class Vector>
  void accelerations(const BodyFrame<Scalar>& f, const AirData<Scalar>& air,
                     const Vector3<Scalar>& force, const Vector3<Scalar>& moment,
                     Vector& dydt) const {
    if (kirchhoff_) {
      kirchhoff_equations_.accelerations(f, air, force, moment, dydt);
    } else {
      paper_.accelerations(f, air, force, moment, dydt);
    }
  }

 private:
  PaperEquations<Scalar> paper_{};
  KirchhoffEquations<Scalar> kirchhoff_equations_{};
  bool kirchhoff_ = false;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_EQUATIONS_OF_MOTION_HPP
