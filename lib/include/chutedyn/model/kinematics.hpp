// The kinematics stage of the right-hand side (MODEL.md section 1): from the
// integrated vector, the body frame every other stage reads (velocities,
// rates, the direction cosines C_eb, the position), and at the end the
// attitude's and the position's rates, eq. (3a-3f).
//
// Two forms, chosen at compile time by the state's size:
//   EulerKinematics       the paper's 12 states, 3-2-1 Euler angles (singular
//                         at theta = +-90 deg: flagged step_flag::euler_singularity)
//   QuaternionKinematics  13 states, the attitude as a quaternion (no singularity)
#ifndef CHUTEDYN_MODEL_KINEMATICS_HPP
#define CHUTEDYN_MODEL_KINEMATICS_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "chutedyn/core/state.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/detail/fused.hpp"
#include "chutedyn/detail/numerics.hpp"
#include "chutedyn/math/quaternion.hpp"
#include "chutedyn/math/rotation.hpp"
#include "chutedyn/math/types.hpp"

namespace chutedyn {

// The state as the other stages read it. Velocities and rates are the
// inputs as the model reads them (detail/numerics.hpp: tiny values may be
// read as zero); c_rc is row r, column c of C_eb (a body vector b is
// C_eb b in Earth axes).
template <typename Scalar>
struct BodyFrame {
  Scalar U, V, W;  // body velocity of C, m/s
  Scalar P, Q, R;  // body rates, rad/s
  Scalar c00, c01, c02, c10, c11, c12, c20, c21, c22;
  Vector3<Scalar> position_m;  // C in Earth axes
  Scalar cos_theta = 1;        // Euler form: cos of the pitch angle (1 in the quaternion form)

  // C's Earth velocity C_eb (U, V, W): eq. (3d-3f).
  Vector3<Scalar> earth_velocity() const {
    return Vector3<Scalar>(mul_add(c02, W, mul_add(c01, V, c00 * U)),
                           mul_add(c12, W, mul_add(c11, V, c10 * U)),
                           mul_add(c22, W, mul_add(c21, V, c20 * U)));
  }
  // An Earth-axes vector in body axes, C_be w = C_eb^T w.
  Vector3<Scalar> to_body(const Vector3<Scalar>& w) const {
    return Vector3<Scalar>(mul_add(c20, w.z(), mul_add(c10, w.y(), c00 * w.x())),
                           mul_add(c21, w.z(), mul_add(c11, w.y(), c01 * w.x())),
                           mul_add(c22, w.z(), mul_add(c12, w.y(), c02 * w.x())));
  }
  // The body z axis in Earth axes (C_eb's last column).
  Vector3<Scalar> axis_earth() const { return Vector3<Scalar>(c02, c12, c22); }
};

namespace detail {
// Velocities and rates, read through the numerical policy.
template <typename Scalar, class Vector>
void read_motion(const Vector& y, BodyFrame<Scalar>& f) {
  using Num = Numerics<Scalar>;
  f.U = Num::input(y(state::u));
  f.V = Num::input(y(state::v));
  f.W = Num::input(y(state::w));
  f.P = Num::input(y(state::p));
  f.Q = Num::input(y(state::q));
  f.R = Num::input(y(state::r));
}
}  // namespace detail

template <typename Scalar>
struct EulerKinematics {
  static constexpr int kSize = kStateSize;
  static constexpr int kPosition = state::x1;
  using Vector = StateVector<Scalar>;

  // What the rates need besides the frame.
  struct Frame : BodyFrame<Scalar> {
    EulerTrig<Scalar> e;
    Scalar inv_cos_theta;  // 1 / cos theta, kept finite at the singularity
  };

  // The singularity of eq. (3a-3c) is flagged, and the divisor kept finite
  // so that the rejected step produces no NaN.
  static Frame frame(const Vector& y, std::uint32_t& flags) {
    using Num = Numerics<Scalar>;
    Frame f;
    detail::read_motion(y, f);
    const EulerTrig<Scalar> e = EulerTrig<Scalar>::from_angles(
        Num::input(y(state::theta)), Num::input(y(state::phi)), Num::input(y(state::psi)));
    using std::abs;
    using std::copysign;
    const Scalar limit(Num::euler_cos_limit);
    const MaskOf<Scalar> singular = !(abs(e.ct) >= limit);
    flags |= detail::flag_if(singular, step_flag::euler_singularity);
    const Scalar ct_safe = choose_lazy(
        singular, [&] { return copysign(limit, e.ct); }, [&] { return e.ct; });
    f.inv_cos_theta = Scalar(1) / ct_safe;
    // C_eb by its entries, as scalars (a 3x3 temporary would go through
    // memory); the sums of products by mul_add (detail/fused.hpp).
    const Scalar sfst = e.sf * e.st, cfst = e.cf * e.st;
    f.c00 = e.ct * e.cp;
    f.c01 = mul_add(sfst, e.cp, -(e.cf * e.sp));
    f.c02 = mul_add(cfst, e.cp, e.sf * e.sp);
    f.c10 = e.ct * e.sp;
    f.c11 = mul_add(sfst, e.sp, e.cf * e.cp);
    f.c12 = mul_add(cfst, e.sp, -(e.sf * e.cp));
    f.c20 = -e.st;
    f.c21 = e.sf * e.ct;
    f.c22 = e.cf * e.ct;
    f.position_m = Vector3<Scalar>(y(kPosition), y(kPosition + 1), y(kPosition + 2));
    f.cos_theta = e.ct;
    // Field by field: a copy of the whole struct keeps the frame in memory.
    f.e.st = e.st;
    f.e.ct = e.ct;
    f.e.sf = e.sf;
    f.e.cf = e.cf;
    f.e.sp = e.sp;
    f.e.cp = e.cp;
    return f;
  }

  // Eq. (3a-3c) and (3d-3f).
  static void rates(const Frame& f, const Vector& /*y*/, Vector& dydt) {
    const EulerTrig<Scalar>& e = f.e;
    const Scalar q_sf_r_cf = mul_add(f.R, e.cf, f.Q * e.sf);
    dydt(state::theta) = mul_add(f.Q, e.cf, -(f.R * e.sf));
    dydt(state::phi) = mul_add(q_sf_r_cf * e.st, f.inv_cos_theta, f.P);
    dydt(state::psi) = q_sf_r_cf * f.inv_cos_theta;
    const Vector3<Scalar> position_rate = f.earth_velocity();
    dydt(kPosition) = position_rate.x();
    dydt(kPosition + 1) = position_rate.y();
    dydt(kPosition + 2) = position_rate.z();
  }
};

template <typename Scalar>
struct QuaternionKinematics {
  static constexpr int kSize = kQuaternionStateSize;
  static constexpr int kPosition = qstate::x1;
  using Vector = QuaternionStateVector<Scalar>;
  using Frame = BodyFrame<Scalar>;

  // C_eb from the quaternion, divided by its norm squared (math/quaternion.hpp).
  static Frame frame(const Vector& y, std::uint32_t& /*flags*/) {
    Frame f;
    detail::read_motion(y, f);
    Scalar c[9];
    quaternion_to_dcm(y(qstate::q0), y(qstate::q0 + 1), y(qstate::q0 + 2), y(qstate::q0 + 3), c);
    f.c00 = c[0];
    f.c01 = c[1];
    f.c02 = c[2];
    f.c10 = c[3];
    f.c11 = c[4];
    f.c12 = c[5];
    f.c20 = c[6];
    f.c21 = c[7];
    f.c22 = c[8];
    f.position_m = Vector3<Scalar>(y(kPosition), y(kPosition + 1), y(kPosition + 2));
    return f;
  }

  // The quaternion's rates, q (x) (0, omega) / 2, and (3d-3f).
  static void rates(const Frame& f, const Vector& y, Vector& dydt) {
    Scalar out[4];
    quaternion_rates(y(qstate::q0), y(qstate::q0 + 1), y(qstate::q0 + 2), y(qstate::q0 + 3), f.P,
                     f.Q, f.R, out);
    for (int i = 0; i < 4; ++i)
      dydt(qstate::q0 + i) = out[i];
    const Vector3<Scalar> position_rate = f.earth_velocity();
    dydt(kPosition) = position_rate.x();
    dydt(kPosition + 1) = position_rate.y();
    dydt(kPosition + 2) = position_rate.z();
  }
};

// The form of a state of size N.
template <typename Scalar, int N>
using KinematicsOf =
    std::conditional_t<N == kStateSize, EulerKinematics<Scalar>, QuaternionKinematics<Scalar>>;

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_KINEMATICS_HPP
